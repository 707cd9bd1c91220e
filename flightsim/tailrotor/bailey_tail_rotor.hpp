#pragma once
// Tail rotor after Bailey (NACA Report 716, 1941) in closed form with tip loss B,
// linear twist and uniform inflow, as GENHEL uses it (model-outline.md, "Tail rotor"):
//   C_T = (a sigma / 2) [theta (B^3/3 + B mu^2/2) + theta_tw (B^4/4 + B^2 mu^2/4) - lambda_t B^2/2],
//   lambda_t = mu_z + lambda_i,  theta = theta_cmd + bias - DELTTR * tan(delta3) * T,
// with one inflow state  lambda_i' = (C_T / (2 sqrt(mu^2 + lambda_t^2)) - lambda_i) / tau,
// tau = (4/(3 pi)) / (Omega V_T) (XKINF in GenHel.jl), and thrust times the fin
// blockage factor BVTTR + (1 - BVTTR)(V/VBVTTR)^2 below VBVTTR.
// Torque: Bailey's closed form as GENHEL codes it (bailey_torque_coefficient), with
// cd = d0 + d1 alpha + d2 alpha^2 and the Lock number; its sense on the airframe is an
// estimate (SOURCES.md).

#include "flightsim/data/uh60a_data.hpp"
#include "flightsim/math/vec.hpp"

namespace rotorship::flightsim {

struct TailRotorInputs {
  Vec3 air_relative_velocity = Vec3::Zero();  ///< velocity of the TR hub relative to the air, body axes, m/s
  double pitch_command = 0;      ///< rad, from the control mixing
  double inflow = 0;             ///< lambda_i state, per Omega_TR R_TR, along -thrust axis
  double density = 1.225;
  double flight_speed_xz = 0;    ///< sqrt(u^2 + w^2) of the aircraft, m/s (for the blockage factor)
};

struct TailRotorOutputs {
  Vec3 force = Vec3::Zero();      ///< on the aircraft, body axes, N
  Vec3 moment_hub = Vec3::Zero(); ///< torque reaction at the hub, body axes, N*m (add r x F separately)
  double thrust = 0;       ///< N, along the thrust axis
  double inflow_rate = 0;  ///< d lambda_i / dt, 1/s
  double ct = 0;
  double cq = 0;       ///< torque coefficient Q / (rho pi R^2 (Omega R)^2 R)
  double torque = 0;   ///< N*m, the torque that drives the tail rotor (> 0 absorbs power)
};

/// Bailey's torque coefficient (GENHEL's CQTR): lambda per Omega R, positive up through the
/// disk (against the thrust), theta the collective pitch at the root (rad) after the delta-3
/// feedback, mu2 the squared in-plane advance ratio. In hover with d1 = d2 = 0 it reduces to
/// -lambda C_T + sigma d0 / 8 (induced plus profile).
double bailey_torque_coefficient(const TailRotorData& d, double lambda, double theta, double mu2, double density);

class BaileyTailRotor {
 public:
  explicit BaileyTailRotor(const TailRotorData& data);
  TailRotorOutputs evaluate(const TailRotorInputs& in) const;
  /// Unit thrust axis in body axes: right and up, cant angle from the vertical plane.
  Vec3 thrust_axis() const { return m_axis; }
  const TailRotorData& data() const { return m_data; }

 private:
  TailRotorData m_data;
  Vec3 m_axis;
};

}  // namespace rotorship::flightsim
