#pragma once
// The flight model's state vector: 6-DOF body with an attitude quaternion (no
// gimbal lock), four blades' flap and lag, rotor azimuth, Pitt-Peters inflow and
// the tail-rotor inflow and GENHEL's dynamic-twist load. SI throughout.

#include <Eigen/Dense>

namespace rotorship::flightsim {

inline constexpr int kBlades = 4;
namespace idx {
inline constexpr int position = 0;    ///< Earth frame x North, y East, z down, m
inline constexpr int quaternion = 3;  ///< body-to-Earth rotation, (w, x, y, z)
inline constexpr int velocity = 7;    ///< inertial velocity in body axes, m/s
inline constexpr int rate = 10;       ///< body angular velocity p, q, r, rad/s
inline constexpr int blades = 13;     ///< per blade: flap, lag, flap rate, lag rate
inline constexpr int azimuth = 29;    ///< blade 1 azimuth, rad
inline constexpr int inflow = 30;     ///< lambda0, lambda1s, lambda1c
inline constexpr int tail_inflow = 33;
inline constexpr int twist_load = 34;  ///< filtered mean blade load for the dynamic twist, N
inline constexpr int count = 35;
}  // namespace idx

using State = Eigen::Matrix<double, idx::count, 1>;
/// Rotor states the trim solves for: 4 x (flap, lag, rates), 3 inflow, tail inflow, twist load.
inline constexpr int kRotorStates = 21;

}  // namespace rotorship::flightsim
