#include "coupling/wind/wind_keys.hpp"

#include <stdexcept>

#include "coupling/case/ship_keys.hpp"

namespace rotorship::wind {

WindProfile read_wind_profile(const casefile::CaseFile& c) {
  WindProfile w;
  w.speed = c.quantity("wind.speed");
  w.from_direction = casefile::wind_from_direction(c);  // the ship section's, if the case has one
  try {
    w.kind = WindProfile::parse_kind(c.text("wind.profile"));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(c.where("wind.profile") + ": " + e.what());
  }
  w.reference_height = c.quantity("wind.reference_height");
  w.power_law_exponent = c.quantity("wind.power_law_exponent");
  w.roughness_length = c.quantity("wind.roughness_length");
  w.ground_z = 0.0;  // generated domains and the flight simulation's Earth frame stand on z = 0
  try {
    w.check();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(c.where("wind") + ": " + e.what());
  }
  return w;
}

}  // namespace rotorship::wind
