#include "cfd/source/blade_element.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rotorship::cfd::source {

double blade_pitch(const BladeParams& blade, double r, double psi) {
  return blade.collective + blade.twist * (r / blade.radius - 0.75) + blade.cyclic_cos * std::cos(psi) +
         blade.cyclic_sin * std::sin(psi);
}

double lift_coefficient(const AirfoilParams& airfoil, double alpha) {
  const double limit = airfoil.stall_angle - airfoil.zero_lift_angle;
  const double a = std::clamp(alpha - airfoil.zero_lift_angle, -limit, limit);
  return airfoil.lift_slope * a;
}

double drag_coefficient(const AirfoilParams& airfoil, double alpha) {
  const double a = alpha - airfoil.zero_lift_angle;
  return airfoil.drag0 + airfoil.drag2 * a * a;
}

double prandtl_tip_loss(int blades, double r_over_radius, double inflow_angle) {
  if (r_over_radius >= 1.0) return 0.0;
  if (!(inflow_angle > 0.0) || !(r_over_radius > 0.0)) return 1.0;
  const double f = 0.5 * blades * (1.0 - r_over_radius) / (r_over_radius * inflow_angle);
  return (2.0 / std::numbers::pi) * std::acos(std::exp(-f));
}

SectionLoads section_loads(const BladeParams& blade, double r, double psi, double u_t, double u_p, double density) {
  SectionLoads s;
  if (r < blade.root_cutout || r > blade.radius) return s;
  s.inflow_angle = std::atan2(u_p, u_t);
  s.alpha = blade_pitch(blade, r, psi) - s.inflow_angle;
  s.tip_loss = blade.tip_loss ? prandtl_tip_loss(blade.blades, r / blade.radius, s.inflow_angle) : 1.0;
  const double q_c = 0.5 * density * (u_t * u_t + u_p * u_p) * blade.chord;
  const double lift = q_c * lift_coefficient(blade.airfoil, s.alpha);
  const double drag = q_c * drag_coefficient(blade.airfoil, s.alpha);
  const double c = std::cos(s.inflow_angle), sn = std::sin(s.inflow_angle);
  s.normal = s.tip_loss * (lift * c - drag * sn);
  s.lead = -s.tip_loss * (lift * sn + drag * c);
  return s;
}

}  // namespace rotorship::cfd::source
