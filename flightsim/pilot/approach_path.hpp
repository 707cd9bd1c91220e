#pragma once
// A timed approach to a hover over a landing spot, for the pilot model:
// a straight ground track toward the spot with a linear speed schedule,
// a descent, and a final vertical let-down; heading held throughout.
//
// With D the horizontal distance from the start to the hover point and T the
// deceleration time, the ground speed falls linearly from V0 = 2 D / T to 0,
// so the distance still to go is
//   r(t) = D (1 - t/T)^2,            0 <= t <= T,
// (d r/dt = -V0 (1 - t/T), d^2 r/dt^2 = V0 / T = 2 D / T^2: the deceleration).
// The height above the hover point falls from dh0 to 0 by the smoothstep
//   dh(t) = dh0 (1 - 3 u^2 + 2 u^3),  u = t/T,
// which starts and ends level (the trim at the start is level flight; the
// largest vertical acceleration is 6 dh0 / T^2). Then, over the let-down time
// Td, the aircraft sinks by `letdown` on a half cosine,
//   z(t) = z_hover + letdown (1 - cos(pi (t - T) / Td)) / 2,
// (level at both ends, largest vertical acceleration letdown pi^2 / (2 Td^2)),
// and holds there.
//
// Alpman et al. (2007) fly "the last 24 s" of an approach to LHA spot 8
// without giving it; shared/reference/geometry.md section 2 gives the
// placeholder this reproduces: 420 ft along a 45 deg line from the port
// quarter, 50 ft to 15 ft above the deck, 25 kt decelerating to a hover at
// 20 s, down to the deck by 24 s, heading 270.

#include <vector>

#include "flightsim/math/vec.hpp"
#include "flightsim/pilot/pilot_model.hpp"

namespace rotorship::flightsim {

struct ApproachSpec {
  Vec3 hover = Vec3::Zero();     ///< hover point, Earth frame (x N, y E, z down), m
  double from_bearing = 0;       ///< rad, clockwise from North: direction from the hover point to the start
  double distance = 0;           ///< m, horizontal, start to hover point
  double start_height = 0;       ///< m, start above the hover point
  double deceleration_time = 0;  ///< s, T
  double letdown = 0;            ///< m, sink after the hover (>= 0)
  double letdown_time = 0;       ///< s, Td (> 0 when letdown > 0)
  double heading = 0;            ///< rad, held
};

class ApproachPath {
 public:
  explicit ApproachPath(ApproachSpec spec);  ///< throws std::invalid_argument naming the field
  Vec3 position(double t) const;             ///< Earth frame; the start before 0, the end after T + Td
  Vec3 velocity(double t) const;             ///< Earth frame, m/s
  Vec3 acceleration(double t) const;         ///< Earth frame, m/s^2
  Vec3 start() const { return position(0.0); }
  double start_speed() const { return 2.0 * m_s.distance / m_s.deceleration_time; }  ///< V0, m/s
  double track() const;                      ///< rad, direction of motion, clockwise from North
  double end_time() const { return m_s.deceleration_time + m_s.letdown_time; }
  const ApproachSpec& spec() const { return m_s; }
  /// The path as pilot waypoints every `interval` s to end_time() (and the end):
  /// the pilot interpolates them linearly and feeds their chord's velocity forward.
  std::vector<Waypoint> waypoints(double interval) const;

 private:
  ApproachSpec m_s;
  Vec3 m_dir;  ///< unit horizontal vector from the start toward the hover point
};

}  // namespace rotorship::flightsim
