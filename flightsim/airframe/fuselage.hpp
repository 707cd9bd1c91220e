#pragma once
// Fuselage aerodynamics from GENHEL's tables of force/q and moment/q in wind
// axes (tables.md, "Fuselage"): alpha = atan2(w, |u|), beta = atan2(v, sqrt(u^2 + w^2)),
// table sideslip psi = -beta;  D/q = DA(alpha) + DB(|psi|), L/q = LA + LB(psi),
// M/q = MA + MB(|psi|), Y/q = YB(psi), R/q = RB(psi), N/q = NB(psi);
// force = q(-D x_w + Y y_w - L z_w), moment = q(R x_w + M y_w + N z_w),
// x_w along the velocity of the fuselage relative to the air.

#include "flightsim/data/uh60a_data.hpp"
#include "flightsim/math/vec.hpp"

namespace rotorship::flightsim {

struct AeroLoads {
  Vec3 force = Vec3::Zero();   ///< body axes, N
  Vec3 moment = Vec3::Zero();  ///< body axes, N*m, about the point the caller names
};

/// `v_rel`: velocity of the aero reference point relative to the air (rotor wash included), body axes.
/// Moment about the aero reference point.
AeroLoads fuselage_loads(const FuselageData& f, const Vec3& v_rel, double density);

}  // namespace rotorship::flightsim
