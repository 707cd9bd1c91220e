#pragma once
// The two participants of a coupled run and the names of their files.

#include <stdexcept>
#include <string>
#include <string_view>

namespace rotorship::protocol {

enum class Side { cfd, flightsim };

inline std::string_view to_string(Side side) { return side == Side::cfd ? "cfd" : "flightsim"; }

inline Side peer_of(Side side) { return side == Side::cfd ? Side::flightsim : Side::cfd; }

/// "cfd" or "flightsim"; anything else throws std::invalid_argument naming the value.
inline Side side_from_string(std::string_view text) {
  if (text == "cfd") return Side::cfd;
  if (text == "flightsim") return Side::flightsim;
  throw std::invalid_argument("unknown side '" + std::string(text) + "': expected 'cfd' or 'flightsim'");
}

}  // namespace rotorship::protocol
