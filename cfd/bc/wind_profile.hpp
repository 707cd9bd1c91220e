#pragma once
// The wind: speed profile with height and direction, meteorological
// convention (the direction it blows FROM, clockwise from North). Earth frame
// x North, y East, z down, so the flow vector is
//   u = -V(h) (cos theta, sin theta, 0),  theta = from_direction,
// and a wind from 270 deg (West) blows towards +y (East).
// Height above ground h = z_ground - z. Profiles of V(h):
//   uniform    V = V_ref
//   power-law  V = V_ref (h / h_ref)^alpha
//   log-law    V = V_ref ln(h / z0) / ln(h_ref / z0)   (0 below z0)
// (e.g. Counihan 1975, Atmos. Environ. 9:871; the paper's Table 2 uses 14 m/s at 24 m.)

#include <cmath>
#include <stdexcept>
#include <string>

#include "cfd/flow/gas.hpp"

namespace rotorship::cfd::bc {

struct WindProfile {
  enum class Kind { uniform, power_law, log_law };
  Kind kind = Kind::uniform;
  double speed = 0.0;             ///< m/s at reference_height
  double from_direction = 0.0;    ///< rad, clockwise from North, where the wind comes from
  double reference_height = 10.0; ///< m
  double power_law_exponent = 1.0 / 7.0;
  double roughness_length = 0.03; ///< m
  double ground_z = 0.0;          ///< m, z of the ground plane (z down)

  static Kind parse_kind(const std::string& name) {
    if (name == "uniform") return Kind::uniform;
    if (name == "power-law") return Kind::power_law;
    if (name == "log-law") return Kind::log_law;
    throw std::invalid_argument("wind.profile: '" + name + "' is not one of uniform, power-law, log-law");
  }

  double speed_at_height(double h) const {
    switch (kind) {
      case Kind::uniform:
        return speed;
      case Kind::power_law:
        return h <= 0.0 ? 0.0 : speed * std::pow(h / reference_height, power_law_exponent);
      case Kind::log_law:
        return h <= roughness_length ? 0.0
                                     : speed * std::log(h / roughness_length) /
                                           std::log(reference_height / roughness_length);
    }
    return speed;
  }

  flow::Vec3 velocity(const flow::Vec3& x) const {
    const double v = speed_at_height(ground_z - x[2]);
    return {-v * std::cos(from_direction), -v * std::sin(from_direction), 0.0};
  }
};

}  // namespace rotorship::cfd::bc
