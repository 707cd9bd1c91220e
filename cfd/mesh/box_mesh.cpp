#include "box_mesh.hpp"

#include <array>
#include <random>
#include <stdexcept>

namespace rotorship::cfd::mesh {
namespace {

double signed_volume6(const Point& a, const Point& b, const Point& c, const Point& d) {
  const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
  const double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
  const double wx = d[0] - a[0], wy = d[1] - a[1], wz = d[2] - a[2];
  return ux * (vy * wz - vz * wy) - uy * (vx * wz - vz * wx) + uz * (vx * wy - vy * wx);
}

}  // namespace

TetMesh make_box_mesh(const BoxMeshSpec& s) {
  if (s.nx < 1 || s.ny < 1 || s.nz < 1)
    throw std::invalid_argument("make_box_mesh: nx, ny, nz must be >= 1");
  if (s.perturbation < 0.0 || s.perturbation >= 0.25)
    throw std::invalid_argument("make_box_mesh: perturbation must be in [0, 0.25) to keep cells valid");
  TetMesh m;
  const int px = s.nx + 1, py = s.ny + 1, pz = s.nz + 1;
  const double hx = (s.upper[0] - s.lower[0]) / s.nx;
  const double hy = (s.upper[1] - s.lower[1]) / s.ny;
  const double hz = (s.upper[2] - s.lower[2]) / s.nz;
  auto node = [&](int i, int j, int k) -> std::int64_t {
    return (static_cast<std::int64_t>(k) * py + j) * px + i;
  };
  std::mt19937_64 rng(s.seed);
  std::uniform_real_distribution<double> jitter(-s.perturbation, s.perturbation);
  m.nodes.resize(static_cast<std::size_t>(px) * py * pz);
  for (int k = 0; k < pz; ++k)
    for (int j = 0; j < py; ++j)
      for (int i = 0; i < px; ++i) {
        Point p{s.lower[0] + i * hx, s.lower[1] + j * hy, s.lower[2] + k * hz};
        const bool interior = i > 0 && i < s.nx && j > 0 && j < s.ny && k > 0 && k < s.nz;
        if (interior && s.perturbation > 0.0) {
          p[0] += jitter(rng) * hx;
          p[1] += jitter(rng) * hy;
          p[2] += jitter(rng) * hz;
        }
        m.nodes[node(i, j, k)] = p;
      }

  // Kuhn subdivision: the 6 monotone paths from corner 0 to corner 7 of the
  // unit cube, each a tetrahedron. Corner c has offsets (c&1, c>>1&1, c>>2&1).
  static constexpr std::array<std::array<int, 4>, 6> kuhn{{
      {0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}}};
  m.tets.reserve(static_cast<std::size_t>(6) * s.nx * s.ny * s.nz);
  for (int k = 0; k < s.nz; ++k)
    for (int j = 0; j < s.ny; ++j)
      for (int i = 0; i < s.nx; ++i) {
        std::array<std::int64_t, 8> c{};
        for (int q = 0; q < 8; ++q) c[q] = node(i + (q & 1), j + ((q >> 1) & 1), k + ((q >> 2) & 1));
        for (const auto& t : kuhn) {
          std::array<std::int64_t, 4> tet{c[t[0]], c[t[1]], c[t[2]], c[t[3]]};
          if (signed_volume6(m.nodes[tet[0]], m.nodes[tet[1]], m.nodes[tet[2]], m.nodes[tet[3]]) < 0.0)
            std::swap(tet[2], tet[3]);
          m.tets.push_back(tet);
        }
      }

  // Boundary: each boundary quad split along the diagonal that the Kuhn tets
  // use on that face (through the quad corner nearest corner 0 and the one
  // nearest corner 7), so the triangles match the tet faces exactly.
  m.group_names = {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"};
  auto add_quad = [&](std::int64_t a, std::int64_t b, std::int64_t c, std::int64_t d, int group) {
    // a = low-low corner, d = high-high corner; b and c the other two.
    m.boundary_faces.push_back({a, b, d});
    m.boundary_face_group.push_back(group);
    m.boundary_faces.push_back({a, c, d});
    m.boundary_face_group.push_back(group);
  };
  for (int k = 0; k < s.nz; ++k)
    for (int j = 0; j < s.ny; ++j) {
      add_quad(node(0, j, k), node(0, j + 1, k), node(0, j, k + 1), node(0, j + 1, k + 1), 0);
      add_quad(node(s.nx, j, k), node(s.nx, j + 1, k), node(s.nx, j, k + 1), node(s.nx, j + 1, k + 1), 1);
    }
  for (int k = 0; k < s.nz; ++k)
    for (int i = 0; i < s.nx; ++i) {
      add_quad(node(i, 0, k), node(i + 1, 0, k), node(i, 0, k + 1), node(i + 1, 0, k + 1), 2);
      add_quad(node(i, s.ny, k), node(i + 1, s.ny, k), node(i, s.ny, k + 1), node(i + 1, s.ny, k + 1), 3);
    }
  for (int j = 0; j < s.ny; ++j)
    for (int i = 0; i < s.nx; ++i) {
      add_quad(node(i, j, 0), node(i + 1, j, 0), node(i, j + 1, 0), node(i + 1, j + 1, 0), 4);
      add_quad(node(i, j, s.nz), node(i + 1, j, s.nz), node(i, j + 1, s.nz), node(i + 1, j + 1, s.nz), 5);
    }
  return m;
}

}  // namespace rotorship::cfd::mesh
