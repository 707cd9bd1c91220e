#pragma once
// Perfect-gas Euler state and the physical flux (paper eqs. 1-3, inviscid):
//   U = (rho, rho u, rho v, rho w, rho E),  W = (rho, u, v, w, p),
//   p = (gamma - 1) (rho E - rho |u|^2 / 2),
//   F(U).n = (rho u_n, rho u u_n + p n, rho H u_n),  H = E + p / rho.
// The numerical (Riemann) flux lives apart, in cfd/flux/.

#include <array>
#include <cmath>

namespace rotorship::cfd::flow {

using Vec3 = std::array<double, 3>;
using Cons = std::array<double, 5>;  ///< conserved: rho, rho u, rho v, rho w, rho E (SI)
using Prim = std::array<double, 5>;  ///< primitive: rho (kg/m^3), u, v, w (m/s), p (Pa)

struct Gas {
  double gamma = 1.4;  ///< ratio of specific heats, air
};

inline Prim to_primitive(const Cons& u, const Gas& g) {
  const double rho = u[0];
  const double inv = 1.0 / rho;
  const double vx = u[1] * inv, vy = u[2] * inv, vz = u[3] * inv;
  const double p = (g.gamma - 1.0) * (u[4] - 0.5 * rho * (vx * vx + vy * vy + vz * vz));
  return {rho, vx, vy, vz, p};
}

inline Cons to_conserved(const Prim& w, const Gas& g) {
  const double rho = w[0];
  const double ke = 0.5 * rho * (w[1] * w[1] + w[2] * w[2] + w[3] * w[3]);
  return {rho, rho * w[1], rho * w[2], rho * w[3], w[4] / (g.gamma - 1.0) + ke};
}

inline double sound_speed(const Prim& w, const Gas& g) { return std::sqrt(g.gamma * w[4] / w[0]); }

/// Physical flux through unit normal n; returns the max wave speed |u_n| + a.
inline double physical_flux(const Prim& w, const Vec3& n, const Gas& g, Cons& f) {
  const double un = w[1] * n[0] + w[2] * n[1] + w[3] * n[2];
  const double rho_e = w[4] / (g.gamma - 1.0) + 0.5 * w[0] * (w[1] * w[1] + w[2] * w[2] + w[3] * w[3]);
  const double m = w[0] * un;
  f = {m, m * w[1] + w[4] * n[0], m * w[2] + w[4] * n[1], m * w[3] + w[4] * n[2], (rho_e + w[4]) * un};
  return std::abs(un) + sound_speed(w, g);
}

}  // namespace rotorship::cfd::flow
