#pragma once
// Subsonic inflow: velocity (the wind profile at the face) and density
// imposed, pressure extrapolated from inside (one characteristic leaves the
// domain through a subsonic inflow; e.g. Blazek 2nd ed. sec. 8.6).

#include "boundary_condition.hpp"
#include "wind_profile.hpp"

namespace rotorship::cfd::bc {

class SubsonicInflow final : public BoundaryCondition {
 public:
  SubsonicInflow(std::string patch, double density, WindProfile wind)
      : BoundaryCondition(std::move(patch)), m_rho(density), m_wind(wind) {}
  std::string type() const override { return "inflow"; }
  void ghost_states(const PatchFaces& faces, std::span<const Prim> inside, std::span<Prim> ghost,
                    double) const override {
    for (std::size_t i = 0; i < inside.size(); ++i) {
      const Vec3 u = m_wind.velocity(faces.centre[i]);
      ghost[i] = {m_rho, u[0], u[1], u[2], inside[i][4]};
    }
  }

 private:
  double m_rho;
  WindProfile m_wind;
};

}  // namespace rotorship::cfd::bc
