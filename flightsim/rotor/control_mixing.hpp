#pragma once
// UH-60A control rigging: cockpit stick positions (inches) to blade pitch.
// GENHEL chain (flightsim/data/uh60a/parameters.yaml, control_mixing):
//   percent = in / perc2in;  m = LNKGAIN * in;  s = MIXGAIN * m;
//   [c1 c2 c3] = SWASHGAIN * [s1 s2 s3] + SWASHBIAS (deg);
//   theta1c = -c1, theta1s = -c2, theta0 = c3; theta_TR = TRGAIN * s4 + TRBIAS (deg).

#include "flightsim/data/uh60a_data.hpp"

namespace rotorship::flightsim {

/// The four cockpit controls in the paper's units. Travel 0..10 in (pedals 0..5.38 in).
struct StickInputs {
  double lateral_in = 5.0;       ///< lateral cyclic, increasing = right
  double longitudinal_in = 5.0;  ///< longitudinal cyclic, increasing = aft (nose up)
  double collective_in = 5.0;    ///< collective, increasing = up
  double pedal_in = 2.69;        ///< pedals, increasing = nose right
};

/// Blade pitch commands, rad. Main-rotor pitch:
/// theta = theta0 + theta1c cos(psi + DELSP) + theta1s sin(psi + DELSP) + twist.
struct PitchCommand {
  double theta0 = 0, theta1c = 0, theta1s = 0;
  double tail_rotor = 0;  ///< tail-rotor collective command, rad (before delta-3 and bias)
};

PitchCommand mix_controls(const ControlMixingData& m, const StickInputs& s);

/// Stick position as a percentage of travel (the stabilator schedule reads collective %).
double collective_percent(const ControlMixingData& m, const StickInputs& s);

}  // namespace rotorship::flightsim
