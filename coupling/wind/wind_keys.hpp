#pragma once
// The wind.* keys of a case file (declared in coupling/case/common_keys.cpp),
// read the same way by both programs.

#include "coupling/case/case_file.hpp"
#include "coupling/wind/wind_profile.hpp"

namespace rotorship::wind {

/// wind.speed, from_direction, profile, reference_height, power_law_exponent,
/// roughness_length; ground at z = 0. A profile it cannot use is an error naming
/// the file, line and key.
WindProfile read_wind_profile(const casefile::CaseFile& c);

}  // namespace rotorship::wind
