#include "flightsim/tailrotor/bailey_tail_rotor.hpp"

#include <cmath>
#include <numbers>

namespace rotorship::flightsim {

BaileyTailRotor::BaileyTailRotor(const TailRotorData& data)
    : m_data(data), m_axis(0.0, std::cos(data.cant), -std::sin(data.cant)) {}

TailRotorOutputs BaileyTailRotor::evaluate(const TailRotorInputs& in) const {
  const auto& d = m_data;
  const double tip = d.omega * d.radius;
  const double area = std::numbers::pi * d.radius * d.radius;
  const double sigma = d.blade_count * d.chord / (std::numbers::pi * d.radius);
  const double B = d.tip_loss;
  // axial flow along -axis (the induced direction) is the hub moving along +axis
  const double mu_z = in.air_relative_velocity.dot(m_axis) / tip;
  const double v2 = in.air_relative_velocity.squaredNorm() / (tip * tip);
  const double mu2 = std::max(v2 - mu_z * mu_z, 0.0);
  const double lt = mu_z + in.inflow;
  const double t1 = B * B / 2, t2 = B * B * B / 3 + B * mu2 / 2, t3 = B * B * B * B / 4 + B * B * mu2 / 4;
  const double ka = d.lift_slope * sigma / 2;
  const double qa = in.density * area * tip * tip;  // thrust per unit C_T
  const double blockage =
      in.flight_speed_xz < d.blockage_speed
          ? d.blockage_hover + (1 - d.blockage_hover) * std::pow(in.flight_speed_xz / d.blockage_speed, 2)
          : 1.0;
  // theta = theta_c - k T with T = qa * blockage * ka (theta t2 + ...): solve the linear feedback
  const double theta_c = in.pitch_command + d.pitch_bias;
  const double k_fb = d.coning_per_thrust * d.tan_delta3;
  const double gain = qa * blockage * ka;
  const double T = gain * (theta_c * t2 + d.twist * t3 - lt * t1) / (1 + gain * t2 * k_fb);
  const double ct = T / (qa * blockage);
  TailRotorOutputs out;
  out.thrust = T;
  out.ct = ct;
  const double vt = std::max(std::sqrt(mu2 + lt * lt), 1e-4);
  const double tau = (4.0 / (3.0 * std::numbers::pi)) / (d.omega * vt);
  out.inflow_rate = (ct / (2 * vt) - in.inflow) / tau;
  out.force = T * m_axis;
  const double cq = ct * lt + sigma * d.d0 / 8 * (1 + 3 * mu2);
  // torque reaction on the aircraft about the thrust axis (sense: estimate, SOURCES.md)
  out.moment_hub = -cq * qa * d.radius * m_axis;
  return out;
}

}  // namespace rotorship::flightsim
