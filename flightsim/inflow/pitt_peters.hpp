#pragma once
// Pitt-Peters three-state dynamic inflow (Peters & HaQuang, J. AHS 33(4), 1988):
//   M lambda' / Omega + V L^-1 lambda = [C_T, C_1s, C_1c],
//   M = diag(128/(75 pi), 16/(45 pi), 16/(45 pi)),
//   L = [1/2, 0, -15 pi X/64; 0, 2(1 + X^2), 0; 15 pi X/64, 0, 2(1 - X^2)],  X = tan(chi/2),
//   (Peters-HaQuang's L with its pitching moment C_M = -C_1c: more lift aft is nose-down;
//   so L(1,3) changes sign and L(3,3) is positive; GENHEL/J-GenHel has the same signs),
//   V = diag(V_T, V_m, V_m), V_T = sqrt(mu^2 + lambda_t^2), V_m = (mu^2 + lambda_t(lambda_t + lambda0))/V_T,
//   lambda_t = lambda0 + mu_z, chi = atan2(mu, lambda_t).
// Induced inflow (downward, per Omega R): lambda0 + r (lambda1s sin psi + lambda1c cos psi),
// psi = 0 aft. L is written in wind axes (psi_w = 0 downstream) and turned into
// shaft axes by the wake's azimuth. C_1s, C_1c are the lift moments
// sum(F_up r sin psi), sum(F_up r cos psi) / (rho pi R^2 (Omega R)^2 R).
// X is limited to 0.85 (chi <= 81 deg): L(3,3) -> 0 in edgewise flow makes the
// 1c state stiff (flightsim/README.md).
// Optional ground effect (no-coupling mode only): the steady uniform inflow is
// scaled by f = 1 - (R/4z)^2 at the same thrust (row 1 of L times f, the mass-flow
// parameters from lambda0/f), so that at constant power T_IGE/T_OGE = 1/(1 - (R/4z)^2)
// (Cheeseman & Bennett, ARC R&M 3021, 1955).

#include <array>

namespace rotorship::flightsim {

struct PittPetersInputs {
  std::array<double, 3> lambda{};  ///< lambda0, lambda1s, lambda1c
  double mu_x = 0, mu_y = 0;       ///< in-plane velocity of the hub relative to the air, shaft axes, per Omega R
  double mu_z = 0;                 ///< axial flow through the disk, downward positive, per Omega R
  double ct = 0, c1s = 0, c1c = 0;
  double omega = 27.0;             ///< rad/s
  double ground_factor = 1.0;      ///< 1 - (R/4z)^2, or 1 out of ground effect
};

/// Time derivatives of the three inflow states, 1/s.
std::array<double, 3> pitt_peters_rates(const PittPetersInputs& in);

/// Steady uniform inflow from momentum theory, lambda = C_T / (2 sqrt(mu^2 + (lambda + mu_z)^2)).
double momentum_inflow(double ct, double mu, double mu_z);

}  // namespace rotorship::flightsim
