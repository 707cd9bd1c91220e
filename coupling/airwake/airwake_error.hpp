#pragma once
// Errors of the airwake database: malformed or corrupt file, a point outside
// the lattice, a time outside the frames, a writer used out of order.

#include <stdexcept>
#include <string>

namespace rotorship::airwake {

class AirwakeError : public std::runtime_error {
 public:
  explicit AirwakeError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace rotorship::airwake
