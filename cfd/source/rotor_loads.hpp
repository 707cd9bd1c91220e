#pragma once
// What a rotor source reports each step: thrust, torque, power and their
// coefficients in the rotorcraft definition
//   CT = T / (rho pi R^2 (Omega R)^2),  CQ = Q / (rho pi R^3 (Omega R)^2),  CP = CQ
// (not the propeller one, T / (rho n^2 D^4)).

#include <string>

namespace rotorship::cfd::source {

struct RotorLoads {
  double time = 0.0;        ///< s
  double thrust = 0.0;      ///< N, on the rotor along its shaft axis
  double torque = 0.0;      ///< N m, aerodynamic torque the shaft must supply
  double power = 0.0;       ///< W = torque * Omega
  double ct = 0.0;          ///< T / (rho pi R^2 (Omega R)^2)
  double cq = 0.0;          ///< Q / (rho pi R^3 (Omega R)^2)
  double mean_inflow = 0.0; ///< m/s, area-weighted mean inflow through the disk (along -shaft axis)
};

/// Coefficients from dimensional loads, rotorcraft definition.
RotorLoads with_coefficients(RotorLoads loads, double density, double radius, double rotor_speed);

/// "name t=... T=... N Q=... N*m P=... W CT=... CQ=... (CT = T/(rho pi R^2 (Omega R)^2))".
std::string format_loads(const std::string& name, const RotorLoads& loads);

}  // namespace rotorship::cfd::source
