#pragma once
// The boundary conditions' wind: the profile both programs share (coupling/wind).

#include "coupling/wind/wind_profile.hpp"

namespace rotorship::cfd::bc {

using WindProfile = rotorship::wind::WindProfile;

}  // namespace rotorship::cfd::bc
