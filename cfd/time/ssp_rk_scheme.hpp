#pragma once
// Explicit strong-stability-preserving Runge-Kutta schemes in the Shu-Osher
// form the solver runs (cfd/flow/euler_solver.cpp): for stages s = 0..S-1
//   U_s+1 = a_s U0 + b_s (U_s + h_s dt L(U_s, t + c_s dt)),   U_0 = U0,
// the step's result U_S. The net weight of each stage's L in U_S (weight_s)
// keeps the solver's conservation ledger. The SSP coefficient C bounds the
// step at which the scheme keeps the forward-Euler step's positivity and TVD
// properties: dt <= C dt_FE (Gottlieb, Ketcheson & Shu 2011, "Strong
// Stability Preserving Runge-Kutta and Multistep Time Discretizations").
//   ssp-rk3    three stages, third order, C = 1 (Shu & Osher 1988, J. Comput.
//              Phys. 77:439, eq. 2.18; cfd/time/ssp_rk3.hpp)
//   ssp-rk4-3  four stages, third order, C = 2 (Kraaijevanger 1991, BIT 31:482;
//              Spiteri & Ruuth 2002, SIAM J. Numer. Anal. 40:469, SSP(4,3)):
//              per evaluation of L it allows C/S = 0.5 of the forward-Euler
//              step against ssp-rk3's 1/3, so 2/3 of the work for one time.
//     U1 = U0 + dt/2 L(U0, t)           U2 = U1 + dt/2 L(U1, t + dt/2)
//     U3 = 2/3 U0 + 1/3 (U2 + dt/2 L(U2, t + dt))
//     U4 = U3 + dt/2 L(U3, t + dt/2)
//   weights (1/6, 1/6, 1/6, 1/2); stage times (0, 1/2, 1, 1/2) dt.

#include <array>
#include <string_view>

#include "cfd/time/ssp_rk3.hpp"

namespace rotorship::cfd::time {

struct SspRkScheme {
  std::string_view name;
  int stages = 0;
  std::array<double, 4> a{}, b{}, h{}, c{}, weight{};
  double ssp_coefficient = 0.0;
};

inline constexpr SspRkScheme k_ssp_rk3{"ssp-rk3", 3,
                                       {SspRk3::a[0], SspRk3::a[1], SspRk3::a[2], 0.0},
                                       {SspRk3::b[0], SspRk3::b[1], SspRk3::b[2], 0.0},
                                       {1.0, 1.0, 1.0, 0.0},
                                       {SspRk3::c[0], SspRk3::c[1], SspRk3::c[2], 0.0},
                                       {SspRk3::weight[0], SspRk3::weight[1], SspRk3::weight[2], 0.0},
                                       1.0};

inline constexpr SspRkScheme k_ssp_rk4_3{"ssp-rk4-3", 4,
                                         {0.0, 0.0, 2.0 / 3.0, 0.0},
                                         {1.0, 1.0, 1.0 / 3.0, 1.0},
                                         {0.5, 0.5, 0.5, 0.5},
                                         {0.0, 0.5, 1.0, 0.5},
                                         {1.0 / 6.0, 1.0 / 6.0, 1.0 / 6.0, 0.5},
                                         2.0};

enum class TimeIntegrator { ssp_rk3, ssp_rk4_3 };

constexpr const SspRkScheme& ssp_rk_scheme(TimeIntegrator t) {
  return t == TimeIntegrator::ssp_rk4_3 ? k_ssp_rk4_3 : k_ssp_rk3;
}

}  // namespace rotorship::cfd::time
