#include "cfd/source/rotor_loads.hpp"

#include <fmt/format.h>

#include <numbers>

namespace rotorship::cfd::source {

RotorLoads with_coefficients(RotorLoads loads, double density, double radius, double rotor_speed) {
  // CT = T / (rho pi R^2 (Omega R)^2), CQ = Q / (rho pi R^3 (Omega R)^2): rotorcraft definition.
  const double tip_speed = rotor_speed * radius;
  const double denom = density * std::numbers::pi * radius * radius * tip_speed * tip_speed;
  loads.ct = denom > 0.0 ? loads.thrust / denom : 0.0;
  loads.cq = denom > 0.0 ? loads.torque / (denom * radius) : 0.0;
  loads.power = loads.torque * rotor_speed;
  return loads;
}

std::string format_loads(const std::string& name, const RotorLoads& loads) {
  return fmt::format(
      "rotor {} t={:.6g} s T={:.6g} N Q={:.6g} N*m P={:.6g} W CT={:.6g} CQ={:.6g} "
      "v_mean={:.4g} m/s (CT = T/(rho pi R^2 (Omega R)^2), rotorcraft definition)",
      name, loads.time, loads.thrust, loads.torque, loads.power, loads.ct, loads.cq, loads.mean_inflow);
}

}  // namespace rotorship::cfd::source
