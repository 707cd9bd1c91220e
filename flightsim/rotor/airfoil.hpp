#pragma once
// Main-rotor section lift and drag from the GENHEL tables (tables.md, "Main-rotor
// airfoil"): |alpha| <= 32 deg uses the (alpha, Mach) band tables, beyond it the
// full-circle tables; Mach clamped to [0, 1]; CD + DCDMR. The yawed-flow angle
// transformation of GENHEL is not applied (flightsim/README.md).

#include "flightsim/data/uh60a_data.hpp"

namespace rotorship::flightsim {

struct SectionCoefficients {
  double cl = 0, cd = 0;
};

/// alpha in rad, any value (wrapped to [-pi, pi]); mach >= 0.
SectionCoefficients section_coefficients(const MainRotorData& r, double alpha, double mach);

}  // namespace rotorship::flightsim
