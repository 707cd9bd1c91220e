#include "far_field.hpp"

#include <cmath>

namespace rotorship::cfd::bc {

void FarField::ghost_states(const PatchFaces& faces, std::span<const Prim> inside, std::span<Prim> ghost,
                            double) const {
  const double g = m_gas.gamma;
  const double ae = std::sqrt(g * m_p / m_rho);
  const double se = m_p / std::pow(m_rho, g);
  for (std::size_t i = 0; i < inside.size(); ++i) {
    const Vec3& n = faces.normal[i];
    const Prim& w = inside[i];
    const Vec3 ue = m_wind.velocity(faces.centre[i]);
    const double ai = std::sqrt(g * w[4] / w[0]);
    const double uni = w[1] * n[0] + w[2] * n[1] + w[3] * n[2];
    const double une = ue[0] * n[0] + ue[1] * n[1] + ue[2] * n[2];
    const double rp = uni + 2.0 * ai / (g - 1.0);
    const double rm = une - 2.0 * ae / (g - 1.0);
    const double unb = 0.5 * (rp + rm);
    const double ab = 0.25 * (g - 1.0) * (rp - rm);
    Vec3 ub;
    double s;
    if (unb > 0.0) {
      s = w[4] / std::pow(w[0], g);
      for (int d = 0; d < 3; ++d) ub[d] = w[1 + d] + (unb - uni) * n[d];
    } else {
      s = se;
      for (int d = 0; d < 3; ++d) ub[d] = ue[d] + (unb - une) * n[d];
    }
    const double rho = std::pow(ab * ab / (g * s), 1.0 / (g - 1.0));
    ghost[i] = {rho, ub[0], ub[1], ub[2], rho * ab * ab / g};
  }
}

}  // namespace rotorship::cfd::bc
