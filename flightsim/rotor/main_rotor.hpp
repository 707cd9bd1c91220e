#pragma once
// Blade-element main rotor: N rigid blades with flap and lag about a common
// offset hinge, lag spring and lag damper, blade-element loads on equal-annulus
// segments, constant rotor speed (a perfect governor).
//
// Equations (derived here; flightsim/README.md "Rotor"): each blade is a rigid
// rod from the hinge h = e e_r(psi) along the unit vector
//   e_b = cos(beta) E_r(P) + sin(beta) e_up,  P = psi + zeta,
// in shaft axes (x fwd, y right, z down), E_r(P) = (-cos P, sin P, 0),
// E_t(P) = (sin P, cos P, 0). Lagrange's equations for q in {beta, zeta}:
//   I_b (de_b/dq) . a_b + S_b (de_b/dq) . (a_h - g) = Q_q,
// with a_b, a_h the inertial second derivatives of e_b and of the hinge
// position (shaft axes turning at the body rate omega; omega' and the hub's
// translational acceleration left out), S_b = MBETA, I_b = IBETA, and Q_q the
// generalised aerodynamic, lag-spring and lag-damper forces.
// The blades' loads on the aircraft are the aerodynamic forces plus the
// inertial reaction of their motion relative to the body,
//   F = sum F_aero - [m_b(h'' + 2w x h') + S_b(e_b'' + 2w x e_b')]  (shaft-relative derivatives),
// so the body equations use the whole aircraft's mass and inertia.

#include <array>
#include <vector>

#include "flightsim/data/uh60a_data.hpp"
#include "flightsim/math/vec.hpp"

namespace rotorship::flightsim {

/// Per-blade state: flap, lag (rad) and their rates (rad/s).
struct BladeState {
  double flap = 0, lag = 0, flap_rate = 0, lag_rate = 0;
};

/// Everything the rotor reads, in shaft axes (x fwd, y right, z down) unless noted.
struct MainRotorInputs {
  double azimuth = 0;        ///< psi of blade 1, rad (0 aft, increasing with rotation)
  Vec3 hub_velocity = Vec3::Zero();       ///< inertial velocity of the hub, m/s
  Vec3 body_rate = Vec3::Zero();          ///< body angular velocity, rad/s
  Vec3 gravity = Vec3::Zero();            ///< gravity vector, m/s^2
  Vec3 hub_from_cg = Vec3::Zero();        ///< hub position relative to the CG, m
  double theta0 = 0, theta1c = 0, theta1s = 0;  ///< rad
  double dynamic_twist_tip = 0;  ///< rad, elastic tip twist, spread by the mode shape (GENHEL's dynamic twist)
  /// Pitt-Peters inflow (downward, per Omega R): lambda0 + r(lambda1s sin P + lambda1c cos P)
  double lambda0 = 0, lambda1s = 0, lambda1c = 0;
  const BladeState* blades = nullptr;          ///< blade_count states
  const Vec3* external_air_velocity = nullptr;  ///< per segment (blade-major), shaft axes; nullptr = still air
  double density = 1.225;
  double speed_of_sound = 340.3;
  bool yawed_flow = false;  ///< GENHEL's yawed-flow transformation (false: 2-D sections, radial flow in the drag only)
};

struct MainRotorOutputs {
  std::vector<BladeState> blade_rates;  ///< d/dt of each blade state
  Vec3 force = Vec3::Zero();        ///< on the aircraft, shaft axes, N
  Vec3 moment = Vec3::Zero();       ///< about the CG, shaft axes, N*m
  double thrust = 0;   ///< aerodynamic force along the shaft, upward, N
  double ct = 0, c1s = 0, c1c = 0;  ///< thrust and first-harmonic lift moments / (rho pi R^2 (Omega R)^2 [R])
  double aero_torque = 0;  ///< N*m, the torque the engine must supply
  double coning = 0, flap_1c = 0, flap_1s = 0;  ///< multiblade flap, rad
  double mean_lag = 0;     ///< rad
  double mean_blade_load = 0;  ///< N, mean over blades of |(normal, in-plane) aerodynamic force| (dynamic twist)
  std::vector<Vec3> segment_position;  ///< relative to the hub, shaft axes, m
  std::vector<Vec3> segment_force;     ///< aerodynamic force ON THE BLADE, shaft axes, N
};

class MainRotor {
 public:
  static constexpr int kMaxSegments = 64;  ///< per blade (fixed-size scratch in evaluate)
  explicit MainRotor(const MainRotorData& data);
  /// Evaluates loads and blade accelerations; `out` keeps its buffers between calls.
  void evaluate(const MainRotorInputs& in, MainRotorOutputs& out) const;
  /// Segment centres relative to the hub, shaft axes (for sampling air velocities).
  void segment_positions(double azimuth, const BladeState* blades, std::vector<Vec3>& out) const;
  int blade_count() const { return m_data.blade_count; }
  int segment_count() const { return static_cast<int>(m_data.segment_radius.size()); }
  const MainRotorData& data() const { return m_data; }
  /// Lag-damper length (m) at flap, lag and pitch angles (parameters.yaml lag_damper.geometry).
  double damper_length(double flap, double lag, double pitch) const;

 private:
  MainRotorData m_data;
  double m_blade_step_sin, m_blade_step_cos;  ///< of 2 pi / blade count
  double m_phase_sin, m_phase_cos;            ///< of the swashplate phase DELSP
  double m_lag_zero_sin, m_lag_zero_cos;      ///< of ZETA0
  double m_tan_delta3;
};

}  // namespace rotorship::flightsim
