#pragma once
// Outer-loop pilot model that flies a prescribed trajectory (after the
// paper's refs. [1], [5]): position error -> velocity command -> attitude
// command -> cyclic; height -> collective; heading -> pedals. Increments are
// added to the trim controls and limited to the sticks' travel.
//   v_cmd = v_path + clamp(K_x e_x, v_max)              (heading axes: forward, right)
//   theta_cmd = theta_trim - clamp(K_u (v_cmd,f - v_f)), phi_cmd = phi_trim + clamp(K_v (v_cmd,r - v_r))
//   lon = lon_trim + K_theta (theta_cmd - theta) - K_q q,   lat = lat_trim + K_phi (phi_cmd - phi) - K_p p
//   col = col_trim + K_h e_h + K_hdot (hdot_cmd - hdot) + K_hi int e_h
//   ped = ped_trim + K_psi e_psi - K_r r
// Default gains come from the hover linearisation (flightsim/README.md):
// attitude loops near 2.5-3 rad/s, velocity 0.5 rad/s, position 0.2 rad/s.

#include <string>
#include <vector>

#include "flightsim/math/vec.hpp"
#include "flightsim/rotor/control_mixing.hpp"

namespace rotorship::flightsim {

struct PilotGains {
  double position = 0.2;        ///< 1/s, velocity command per position error
  double position_integral = 0.01;  ///< 1/s^2
  double max_speed = 5.0;       ///< m/s, limit of the position loop's velocity command
  double velocity = 0.05;       ///< rad/(m/s), attitude command per velocity error
  double max_attitude = 0.175;  ///< rad, limit of the attitude commands about trim
  double pitch = 16.0;          ///< in/rad
  double pitch_rate = 8.0;      ///< in/(rad/s)
  double roll = 4.0;            ///< in/rad
  double roll_rate = 0.5;       ///< in/(rad/s)
  double height = 0.37;         ///< in/m
  double height_rate = 0.46;    ///< in/(m/s)
  double height_integral = 0.05;  ///< in/(m*s)
  double heading = 4.8;         ///< in/rad
  double yaw_rate = 3.7;        ///< in/(rad/s)
};

/// One point of a timed path (Earth frame, SI; heading in rad).
struct Waypoint {
  double time = 0;
  Vec3 position = Vec3::Zero();
  double heading = 0;
};

/// Station keeping is a single waypoint held for ever.
class Trajectory {
 public:
  explicit Trajectory(std::vector<Waypoint> points);  ///< times strictly increasing; throws otherwise
  Waypoint at(double t) const;        ///< linear interpolation, held at the ends
  Vec3 velocity(double t) const;      ///< path velocity (zero outside the path)
  const std::vector<Waypoint>& points() const { return m_points; }

 private:
  std::vector<Waypoint> m_points;
};

struct PilotTrim {
  StickInputs controls;
  double roll = 0, pitch = 0;
};

class PilotModel {
 public:
  PilotModel(PilotGains gains, Trajectory path, PilotTrim trim);
  /// Controls for time t from the aircraft's position (Earth, m), Earth velocity,
  /// Euler angles (rad) and body rates; `dt` advances the integrators.
  StickInputs controls(double t, const Vec3& position, const Vec3& velocity_earth, const Vec3& euler,
                       const Vec3& body_rate, double dt);
  const Trajectory& path() const { return m_path; }

 private:
  PilotGains m_g;
  Trajectory m_path;
  PilotTrim m_trim;
  double m_height_integral = 0;
  Vec3 m_position_integral = Vec3::Zero();
};

}  // namespace rotorship::flightsim
