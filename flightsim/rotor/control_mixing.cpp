#include "flightsim/rotor/control_mixing.hpp"

#include "coupling/units/units.hpp"

namespace rotorship::flightsim {

PitchCommand mix_controls(const ControlMixingData& m, const StickInputs& s) {
  const double stick_in[4] = {s.lateral_in, s.longitudinal_in, s.collective_in, s.pedal_in};
  double link[4], servo[4] = {0, 0, 0, 0};
  for (int i = 0; i < 4; ++i) link[i] = m.link_gain[i] * stick_in[i];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) servo[i] += m.mix_gain[i][j] * link[j];
  double c_deg[3];
  for (int i = 0; i < 3; ++i) {
    c_deg[i] = m.swash_bias[i];
    for (int j = 0; j < 3; ++j) c_deg[i] += m.swash_gain[i][j] * servo[j];
  }
  PitchCommand p;
  p.theta1c = -c_deg[0] * units::deg;
  p.theta1s = -c_deg[1] * units::deg;
  p.theta0 = c_deg[2] * units::deg;
  p.tail_rotor = (m.tr_gain * servo[3] + m.tr_bias) * units::deg;
  return p;
}

double collective_percent(const ControlMixingData& m, const StickInputs& s) {
  return s.collective_in / m.percent_to_in[2];
}

}  // namespace rotorship::flightsim
