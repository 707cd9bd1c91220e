#pragma once
// SI conversion factors, the only place a non-SI unit appears in code.
// Everything inside a computation is SI (m, kg, s, K, Pa, rad, N). Readers and
// writers multiply by these at the edge; a variable holding a non-SI value
// says so in its name (altitude_ft, collective_in).

#include <numbers>

namespace rotorship::units {

// Exact definitions (NIST SP 811, appendix B).
inline constexpr double ft = 0.3048;                 // m
inline constexpr double in = 0.0254;                 // m
inline constexpr double nmi = 1852.0;                // m
inline constexpr double kt = nmi / 3600.0;           // m/s
inline constexpr double lb = 0.45359237;             // kg (pound mass)
inline constexpr double g0 = 9.80665;                // m/s^2, standard gravity
inline constexpr double lbf = lb * g0;               // N
inline constexpr double slug = lbf / ft;             // kg
inline constexpr double deg = std::numbers::pi / 180.0;  // rad
inline constexpr double rpm = 2.0 * std::numbers::pi / 60.0;  // rad/s
inline constexpr double hp = 550.0 * ft * lbf;       // W (mechanical horsepower)
inline constexpr double psf = lbf / (ft * ft);       // Pa

// Convenience inverse factors for writers: value_ft = value_m * per_ft.
inline constexpr double per_ft = 1.0 / ft;
inline constexpr double per_in = 1.0 / in;
inline constexpr double per_kt = 1.0 / kt;
inline constexpr double per_deg = 1.0 / deg;

}  // namespace rotorship::units
