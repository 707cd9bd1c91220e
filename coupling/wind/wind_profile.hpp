#pragma once
// The wind, the same for both programs: speed profile with height and direction,
// meteorological convention (the direction it blows FROM, clockwise from North).
// Earth frame x North, y East, z down, so the flow vector is
//   u = -V(h) (cos theta, sin theta, 0),  theta = from_direction,
// and a wind from 270 deg (West) blows towards +y (East).
// Height above ground h = z_ground - z. Profiles of V(h):
//   uniform    V = V_ref
//   power-law  V = V_ref (h / h_ref)^alpha   (0 at and below the ground)
//   log-law    V = V_ref ln(h / z0) / ln(h_ref / z0)   (0 at and below z0)
// (e.g. Counihan 1975, Atmos. Environ. 9:871; the paper's Table 2 uses 14 m/s at 24 m.)

#include <array>
#include <cmath>
#include <string>

namespace rotorship::wind {

struct WindProfile {
  enum class Kind { uniform, power_law, log_law };
  Kind kind = Kind::uniform;
  double speed = 0.0;             ///< m/s at reference_height
  double from_direction = 0.0;    ///< rad, clockwise from North, where the wind comes from
  double reference_height = 10.0; ///< m
  double power_law_exponent = 1.0 / 7.0;
  double roughness_length = 0.03; ///< m
  double ground_z = 0.0;          ///< m, z of the ground plane (z down)

  /// "uniform", "power-law" or "log-law"; anything else throws std::invalid_argument naming wind.profile.
  static Kind parse_kind(const std::string& name);
  /// Throws std::invalid_argument if the profile's heights cannot define it (h_ref > 0; 0 < z0 < h_ref).
  void check() const;

  double speed_at_height(double h) const;
  /// Air velocity at Earth z (the wind is horizontal and depends on height only).
  std::array<double, 3> velocity_at_z(double z) const {
    const double v = speed_at_height(ground_z - z);
    return {-v * std::cos(from_direction), -v * std::sin(from_direction), 0.0};
  }
  std::array<double, 3> velocity(const std::array<double, 3>& x) const { return velocity_at_z(x[2]); }
};

}  // namespace rotorship::wind
