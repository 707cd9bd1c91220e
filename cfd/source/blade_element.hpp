#pragma once
// Blade-element theory of one section (the f0 of paper eq. 5, and the
// standalone BEMT): pitch, angle of attack from the section's in-plane and
// normal velocities, lift and drag, Prandtl's tip loss. Following Leishman,
// "Principles of Helicopter Aerodynamics" (2nd ed.), sec. 3.2 and 3.3.
//   phi = atan2(U_P, U_T),  alpha = theta - phi,  U^2 = U_T^2 + U_P^2
//   dL = 1/2 rho U^2 c cl(alpha),  dD = 1/2 rho U^2 c cd(alpha)
//   normal (thrust) per span   = F (dL cos phi - dD sin phi)
//   in-plane per span, along the blade's travel = -F (dL sin phi + dD cos phi)
// F is Prandtl's tip-loss factor, applied here as a factor on the section
// loads (as actuator-disk and actuator-line codes do), so that the BEMT and the
// CFD disk solve the same problem: F = (2/pi) acos(exp(-Nb (1 - r/R) / (2 (r/R) phi))).

#include "cfd/source/rotor_params.hpp"

namespace rotorship::cfd::source {

/// theta = collective + twist (r/R - 0.75) + cyclic_cos cos psi + cyclic_sin sin psi.
double blade_pitch(const BladeParams& blade, double r, double psi);

/// cl = a (alpha - alpha0), held at its value at +-(alpha_stall - alpha0) beyond.
double lift_coefficient(const AirfoilParams& airfoil, double alpha);
/// cd = cd0 + cd2 (alpha - alpha0)^2.
double drag_coefficient(const AirfoilParams& airfoil, double alpha);

/// Prandtl's tip-loss factor (1 where phi <= 0 or r >= R gives 0).
double prandtl_tip_loss(int blades, double r_over_radius, double inflow_angle);

struct SectionLoads {
  double normal = 0.0;   ///< N/m on the blade, along the shaft axis (thrust direction)
  double lead = 0.0;     ///< N/m on the blade, along its direction of travel (negative: drag)
  double alpha = 0.0;    ///< rad
  double inflow_angle = 0.0;  ///< phi, rad
  double tip_loss = 1.0;
};

/// Loads per unit span at radius r (m), azimuth psi, with in-plane velocity
/// U_T (m/s, towards the leading edge) and normal velocity U_P (m/s, down
/// through the disk, i.e. against the thrust). Zero inside the root cut-out
/// and beyond the tip.
SectionLoads section_loads(const BladeParams& blade, double r, double psi, double u_t, double u_p, double density);

}  // namespace rotorship::cfd::source
