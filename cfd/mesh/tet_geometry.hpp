#pragma once
// Geometric measures of one tetrahedron and one triangle, shared by the
// readers (orientation), the checks and the statistics.

#include <algorithm>
#include <array>
#include <cmath>

#include "tet_mesh.hpp"

namespace rotorship::cfd::mesh {

/// Six times the signed volume of tet (a, b, c, d): (b-a) . ((c-a) x (d-a)).
/// Positive when (b-a, c-a, d-a) is a right-handed triple.
inline double signed_volume6(const Point& a, const Point& b, const Point& c, const Point& d) {
  const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
  const double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
  const double wx = d[0] - a[0], wy = d[1] - a[1], wz = d[2] - a[2];
  return ux * (vy * wz - vz * wy) - uy * (vx * wz - vz * wx) + uz * (vx * wy - vy * wx);
}

inline double squared_distance(const Point& a, const Point& b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1], dz = b[2] - a[2];
  return dx * dx + dy * dy + dz * dz;
}

/// Signed volume (m^3) of cell c of the mesh.
inline double tet_volume(const TetMesh& m, std::size_t c) {
  const auto& t = m.tets[c];
  return signed_volume6(m.nodes[t[0]], m.nodes[t[1]], m.nodes[t[2]], m.nodes[t[3]]) / 6.0;
}

inline Point tet_centroid(const TetMesh& m, std::size_t c) {
  const auto& t = m.tets[c];
  Point p{0.0, 0.0, 0.0};
  for (int k = 0; k < 4; ++k)
    for (int d = 0; d < 3; ++d) p[d] += 0.25 * m.nodes[t[k]][d];
  return p;
}

/// Sum of the squared lengths of the 6 edges (m^2).
inline double tet_edge_length2_sum(const TetMesh& m, std::size_t c) {
  const auto& t = m.tets[c];
  double s = 0.0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) s += squared_distance(m.nodes[t[i]], m.nodes[t[j]]);
  return s;
}

/// Longest edge (m).
inline double tet_max_edge(const TetMesh& m, std::size_t c) {
  const auto& t = m.tets[c];
  double s = 0.0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) s = std::max(s, squared_distance(m.nodes[t[i]], m.nodes[t[j]]));
  return std::sqrt(s);
}

/// Mean-ratio quality in [0, 1], 1 for the regular tetrahedron, <= 0 when
/// inverted: q = 12 (3|V|)^(2/3) sign(V) / sum l_i^2 (Liu & Joe 1994, "Relationship
/// between tetrahedron shape measures", BIT 34, eta measure).
inline double tet_mean_ratio(const TetMesh& m, std::size_t c) {
  const double v = tet_volume(m, c);
  const double l2 = tet_edge_length2_sum(m, c);
  if (l2 <= 0.0) return 0.0;
  const double q = 12.0 * std::cbrt(9.0 * v * v) / l2;
  return v < 0.0 ? -q : q;
}

/// Edge length (m) of the regular tetrahedron of volume |v|: a = (6 sqrt(2) |v|)^(1/3).
inline double equivalent_edge(double v) { return std::cbrt(6.0 * std::sqrt(2.0) * std::abs(v)); }

/// Area (m^2) of triangle (a, b, c): |(b-a) x (c-a)| / 2.
inline double triangle_area(const Point& a, const Point& b, const Point& c) {
  const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
  const double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
  const double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
  return 0.5 * std::sqrt(nx * nx + ny * ny + nz * nz);
}

}  // namespace rotorship::cfd::mesh
