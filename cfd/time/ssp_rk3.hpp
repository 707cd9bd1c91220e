#pragma once
// Third-order strong-stability-preserving Runge-Kutta of Shu & Osher (1988,
// J. Comput. Phys. 77:439, eq. 2.18; Gottlieb & Shu 1998, Math. Comp. 67:73):
//   U1 = U0 + dt L(U0, t)
//   U2 = 3/4 U0 + 1/4 (U1 + dt L(U1, t + dt))
//   U3 = 1/3 U0 + 2/3 (U2 + dt L(U2, t + dt/2))
// Stage s: U_s = a_s U0 + b_s (U_{s-1} + dt L(U_{s-1}, t + c_s dt)).
// The net weight of each stage's L in U3 is (1/6, 1/6, 2/3) (conservation
// ledger of the solver).

#include <array>

namespace rotorship::cfd::time {

struct SspRk3 {
  static constexpr int stages = 3;
  static constexpr std::array<double, 3> a{0.0, 0.75, 1.0 / 3.0};
  static constexpr std::array<double, 3> b{1.0, 0.25, 2.0 / 3.0};
  static constexpr std::array<double, 3> c{0.0, 1.0, 0.5};  ///< stage time offsets, fractions of dt
  static constexpr std::array<double, 3> weight{1.0 / 6.0, 1.0 / 6.0, 2.0 / 3.0};
};

}  // namespace rotorship::cfd::time
