#pragma once
// Subsonic outflow at fixed static pressure: p imposed, density and velocity
// extrapolated from inside (four characteristics leave, one enters).

#include "boundary_condition.hpp"

namespace rotorship::cfd::bc {

class SubsonicOutflow final : public BoundaryCondition {
 public:
  SubsonicOutflow(std::string patch, double pressure) : BoundaryCondition(std::move(patch)), m_p(pressure) {}
  std::string type() const override { return "outflow"; }
  void ghost_states(const PatchFaces&, std::span<const Prim> inside, std::span<Prim> ghost,
                    double) const override {
    for (std::size_t i = 0; i < inside.size(); ++i) ghost[i] = {inside[i][0], inside[i][1], inside[i][2], inside[i][3], m_p};
  }

 private:
  double m_p;
};

}  // namespace rotorship::cfd::bc
