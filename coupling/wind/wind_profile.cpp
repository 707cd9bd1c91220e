#include "coupling/wind/wind_profile.hpp"

#include <cmath>
#include <stdexcept>

namespace rotorship::wind {

WindProfile::Kind WindProfile::parse_kind(const std::string& name) {
  if (name == "uniform") return Kind::uniform;
  if (name == "power-law") return Kind::power_law;
  if (name == "log-law") return Kind::log_law;
  throw std::invalid_argument("wind.profile: '" + name + "' is not one of uniform, power-law, log-law");
}

void WindProfile::check() const {
  if (kind != Kind::uniform && !(reference_height > 0))
    throw std::invalid_argument("wind.reference_height must be > 0 for a power-law or log-law profile");
  if (kind == Kind::log_law && !(roughness_length > 0 && roughness_length < reference_height))
    throw std::invalid_argument("wind.roughness_length must be > 0 and below wind.reference_height for a log-law profile");
}

double WindProfile::speed_at_height(double h) const {
  switch (kind) {
    case Kind::uniform:
      return speed;
    case Kind::power_law:
      return h <= 0.0 ? 0.0 : speed * std::pow(h / reference_height, power_law_exponent);
    case Kind::log_law:
      return h <= roughness_length
                 ? 0.0
                 : speed * std::log(h / roughness_length) / std::log(reference_height / roughness_length);
  }
  return speed;
}

}  // namespace rotorship::wind
