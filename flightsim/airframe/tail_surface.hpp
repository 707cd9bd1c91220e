#pragma once
// Horizontal stabilator and vertical fin as lifting surfaces with CL, CD tables
// vs local angle (parameters.yaml horizontal_tail, vertical_tail):
//   L = q S CL(alpha_l), D = q S CD(alpha_l), drag against the local velocity,
//   lift perpendicular to it in the plane normal to the span.
// Stabilator: alpha_l = atan2(w, u) + incidence, span = +y.
// Fin: alpha_l = atan2(v, u), span = -z (positive lift pushes the tail left).

#include "flightsim/airframe/fuselage.hpp"

namespace rotorship::flightsim {

enum class SurfaceKind { horizontal, vertical };

/// `v_rel`: velocity of the surface relative to the air, body axes (all
/// interference already applied). Moment is zero (loads at the aero centre).
AeroLoads tail_surface_loads(const SurfaceData& s, SurfaceKind kind, const Vec3& v_rel, double incidence,
                             double density);

/// Stabilator incidence, rad (parameters.yaml stabilator_schedule).
/// veq_kt: equivalent airspeed, collective_pct: collective stick %, q: pitch rate rad/s,
/// ay_g: lateral acceleration in g.
double stabilator_schedule(double veq_kt, double collective_pct, double pitch_rate, double ay_g);

}  // namespace rotorship::flightsim
