#pragma once
// Characteristic far field: the boundary state from the Riemann invariants
// normal to the face (e.g. Blazek, "Computational Fluid Dynamics: Principles
// and Applications", 2nd ed., sec. 8.6; Whitfield & Janus 1984):
//   R+ = u_n,i + 2 a_i/(g-1),  R- = u_n,e - 2 a_e/(g-1),
//   u_n,b = (R+ + R-)/2,  a_b = (g-1)(R+ - R-)/4,
// tangential velocity and entropy p/rho^g from inside on outflow (u_n,b > 0),
// from the external state on inflow. External state: (rho_inf, wind(x), p_inf).

#include "boundary_condition.hpp"
#include "wind_profile.hpp"

namespace rotorship::cfd::bc {

class FarField final : public BoundaryCondition {
 public:
  FarField(std::string patch, flow::Gas gas, double density, double pressure, WindProfile wind)
      : BoundaryCondition(std::move(patch)), m_gas(gas), m_rho(density), m_p(pressure), m_wind(wind) {}
  std::string type() const override { return "far-field"; }
  void ghost_states(const PatchFaces& faces, std::span<const Prim> inside, std::span<Prim> ghost,
                    double time) const override;

 private:
  flow::Gas m_gas;
  double m_rho, m_p;
  WindProfile m_wind;
};

}  // namespace rotorship::cfd::bc
