#pragma once
// atan2 by octant reduction and an odd polynomial atan(t) = t P(t^2) on [0, 1],
// fitted here (least squares with reweighting, degree 19 in t): |error| < 1e-9 rad
// (tests/unit/flightsim measures it). Used for the blade inflow angle, where
// std::atan2 was a fifth of the model's time.

#include <cmath>
#include <numbers>

namespace rotorship::flightsim {

inline double fast_atan2(double y, double x) {
  constexpr double c[10] = {0.99999998401363888,  -0.33333194335602878, 0.19996620995434328,
                            -0.14248386827391532, 0.10882122300601822,  -0.082224721045447036,
                            0.055141198719453208, -0.028578918436435709, 0.0096051683839485785,
                            -0.0015161704350119126};
  const double ax = std::abs(x), ay = std::abs(y);
  if (ax == 0.0 && ay == 0.0) return 0.0;
  const bool swap = ay > ax;
  const double t = swap ? ax / ay : ay / ax;
  const double t2 = t * t;
  double p = c[9];
  for (int k = 8; k >= 0; --k) p = p * t2 + c[k];
  double a = t * p;
  if (swap) a = 0.5 * std::numbers::pi - a;
  if (x < 0) a = std::numbers::pi - a;
  return y < 0 ? -a : a;
}

}  // namespace rotorship::flightsim
