#pragma once
// The flight model's state vector: 6-DOF body with an attitude quaternion (no
// gimbal lock), each blade's flap and lag, rotor azimuth, Pitt-Peters inflow and
// the tail-rotor inflow and GENHEL's dynamic-twist load. SI throughout.
//
// The body part has fixed offsets (idx::); the rotor part's offsets depend on
// the aircraft's blade count and come from its StateLayout. The vector is
// dynamically sized with a fixed capacity, so it never allocates.

#include <Eigen/Dense>

#include "flightsim/math/vec.hpp"

namespace rotorship::flightsim {

inline constexpr int kMaxBlades = 8;  ///< capacity of the state vector (the UH-60A has 4)

namespace idx {
inline constexpr int position = 0;    ///< Earth frame x North, y East, z down, m
inline constexpr int quaternion = 3;  ///< body-to-Earth rotation, (w, x, y, z)
inline constexpr int velocity = 7;    ///< inertial velocity in body axes, m/s
inline constexpr int rate = 10;       ///< body angular velocity p, q, r, rad/s
inline constexpr int blades = 13;     ///< per blade: flap, lag, flap rate, lag rate
inline constexpr int body_count = 13; ///< states of the rigid body (position to rate)
}  // namespace idx

/// Offsets of the rotor states for an aircraft with `blade_count` main-rotor blades.
struct StateLayout {
  int blade_count = 4;
  constexpr int blade(int k) const { return idx::blades + 4 * k; }  ///< flap, lag, flap rate, lag rate
  constexpr int azimuth() const { return idx::blades + 4 * blade_count; }  ///< blade 1 azimuth, rad
  constexpr int inflow() const { return azimuth() + 1; }  ///< lambda0, lambda1s, lambda1c
  constexpr int tail_inflow() const { return inflow() + 3; }
  constexpr int twist_load() const { return tail_inflow() + 1; }  ///< filtered mean blade load, N
  constexpr int count() const { return twist_load() + 1; }
  /// Rotor states the trim solves for: per blade (flap, lag, rates), 3 inflow, tail inflow, twist load.
  constexpr int rotor_states() const { return 4 * blade_count + 5; }
};

inline constexpr int kMaxStateCount = StateLayout{kMaxBlades}.count();
inline constexpr int kMaxRotorStates = StateLayout{kMaxBlades}.rotor_states();

using State = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxStateCount, 1>;
/// The trim's rotor unknowns (StateLayout::rotor_states() of them).
using RotorVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxRotorStates, 1>;

/// Euler angles (roll, pitch, heading; 3-2-1) of the body-to-Earth quaternion.
Vec3 euler_angles(const State& x);
/// Body-to-Earth quaternion of 3-2-1 Euler angles, as (w, x, y, z).
Eigen::Vector4d quaternion_from_euler(double roll, double pitch, double heading);
Mat3 body_to_earth(const State& x);

}  // namespace rotorship::flightsim
