#pragma once
// Test fixture: the cells of a box mesh (cfd/mesh/box_mesh.hpp) as a CellView
// for the rotor sources, with centroids and volumes computed here and a
// prescribed velocity field; optionally only the cells a predicate keeps
// (one rank's share in the MPI tests).

#include <cmath>
#include <functional>
#include <vector>

#include "cfd/mesh/box_mesh.hpp"
#include "cfd/source/momentum_source.hpp"

namespace rotorship::cfd::source::testing {

struct BoxCells {
  std::vector<Vec3> centroid;
  std::vector<double> volume;
  std::vector<double> density;
  std::vector<Vec3> velocity;
  std::function<void(std::span<double>)> sum_over_ranks;  // empty: one rank

  CellView view() const { return CellView{centroid, volume, density, velocity, sum_over_ranks}; }
  std::size_t size() const { return centroid.size(); }
  void set_velocity(const std::function<Vec3(const Vec3&)>& field) {
    for (std::size_t i = 0; i < size(); ++i) velocity[i] = field(centroid[i]);
  }
};

inline BoxCells make_box_cells(const mesh::BoxMeshSpec& spec, double density = 1.225,
                               const std::function<bool(const Vec3&)>& keep = {}) {
  const mesh::TetMesh m = mesh::make_box_mesh(spec);
  BoxCells c;
  for (const auto& t : m.tets) {
    const auto& a = m.nodes[static_cast<std::size_t>(t[0])];
    const auto& b = m.nodes[static_cast<std::size_t>(t[1])];
    const auto& cc = m.nodes[static_cast<std::size_t>(t[2])];
    const auto& d = m.nodes[static_cast<std::size_t>(t[3])];
    Vec3 x{};
    for (int k = 0; k < 3; ++k) x[k] = 0.25 * (a[k] + b[k] + cc[k] + d[k]);
    if (keep && !keep(x)) continue;
    const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
    const double vx = cc[0] - a[0], vy = cc[1] - a[1], vz = cc[2] - a[2];
    const double wx = d[0] - a[0], wy = d[1] - a[1], wz = d[2] - a[2];
    const double v6 = ux * (vy * wz - vz * wy) - uy * (vx * wz - vz * wx) + uz * (vx * wy - vy * wx);
    c.centroid.push_back(x);
    c.volume.push_back(std::abs(v6) / 6.0);
  }
  c.density.assign(c.size(), density);
  c.velocity.assign(c.size(), Vec3{0.0, 0.0, 0.0});
  return c;
}

/// sum_i f_i V_i over this rank's cells.
inline Vec3 force_sum(const BoxCells& c, const std::vector<Vec3>& f) {
  Vec3 s{0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < c.size(); ++i)
    for (int k = 0; k < 3; ++k) s[k] += f[i][k] * c.volume[i];
  return s;
}

}  // namespace rotorship::cfd::source::testing
