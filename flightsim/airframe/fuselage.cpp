#include "flightsim/airframe/fuselage.hpp"

#include <cmath>

#include "coupling/units/units.hpp"

namespace rotorship::flightsim {

AeroLoads fuselage_loads(const FuselageData& f, const Vec3& v, double density) {
  AeroLoads out;
  const double V = v.norm();
  if (V < 1e-6) return out;
  const double vxz = std::hypot(v.x(), v.z());
  const double alpha_deg = std::atan2(v.z(), std::abs(v.x())) * units::per_deg;
  const double beta = std::atan2(v.y(), vxz);
  const double psi_deg = -beta * units::per_deg;
  const double q = 0.5 * density * V * V;
  const double D = f.drag_alpha(alpha_deg) + f.drag_beta(std::abs(psi_deg));
  const double L = f.lift_alpha(alpha_deg) + f.lift_beta(psi_deg);
  const double M = f.pitch_alpha(alpha_deg) + f.pitch_beta(std::abs(psi_deg));
  const double Y = f.side_beta(psi_deg), Rm = f.roll_beta(psi_deg), N = f.yaw_beta(psi_deg);
  const Vec3 xw = v / V;
  const double sa = vxz > 1e-9 ? v.z() / vxz : 0.0, ca = vxz > 1e-9 ? v.x() / vxz : 1.0;
  const Vec3 zw(-sa, 0.0, ca);
  const Vec3 yw = zw.cross(xw);
  out.force = q * (-D * xw + Y * yw - L * zw);
  out.moment = q * (Rm * xw + M * yw + N * zw);
  return out;
}

}  // namespace rotorship::flightsim
