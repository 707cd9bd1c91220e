#pragma once
// Classical fourth-order Runge-Kutta step (Butcher 2008, table 235):
//   k1 = f(t, x), k2 = f(t + h/2, x + h k1/2), k3 = f(t + h/2, x + h k2/2),
//   k4 = f(t + h, x + h k3), x_{n+1} = x_n + h (k1 + 2k2 + 2k3 + k4)/6.
// Global error O(h^4); tests/verification/flightsim measures the order.

namespace rotorship::flightsim {

/// One RK4 step of x' = f(t, x) for any vector type with +, scalar *.
/// Returns the RK4-weighted mean slope (k1 + 2k2 + 2k3 + k4)/6 in `mean_slope`.
template <class Vec, class F>
Vec rk4_step(F&& f, double t, const Vec& x, double h, Vec* mean_slope = nullptr) {
  const Vec k1 = f(t, x);
  const Vec k2 = f(t + 0.5 * h, Vec(x + (0.5 * h) * k1));
  const Vec k3 = f(t + 0.5 * h, Vec(x + (0.5 * h) * k2));
  const Vec k4 = f(t + h, Vec(x + h * k3));
  const Vec slope = (k1 + 2.0 * k2 + 2.0 * k3 + k4) / 6.0;
  if (mean_slope) *mean_slope = slope;
  return Vec(x + h * slope);
}

}  // namespace rotorship::flightsim
