#include "dual_graph.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace rotorship::cfd::parallel {
namespace {

struct FaceKey {
  std::array<std::int64_t, 3> nodes;
  std::int64_t id;  // cell*4+k for cell faces; -(b+1) for boundary faces
};

std::array<std::int64_t, 3> sorted3(std::int64_t a, std::int64_t b, std::int64_t c) {
  std::array<std::int64_t, 3> s{a, b, c};
  std::sort(s.begin(), s.end());
  return s;
}

}  // namespace

DualGraph build_dual_graph(const mesh::TetMesh& m) {
  const std::int64_t nc = static_cast<std::int64_t>(m.tets.size());
  const std::int64_t nb = static_cast<std::int64_t>(m.boundary_faces.size());
  std::vector<FaceKey> keys;
  keys.reserve(static_cast<std::size_t>(4 * nc + nb));
  for (std::int64_t c = 0; c < nc; ++c) {
    const auto& t = m.tets[c];
    for (int k = 0; k < 4; ++k) {
      const int a = (k + 1) % 4, b = (k + 2) % 4, d = (k + 3) % 4;
      keys.push_back({sorted3(t[a], t[b], t[d]), 4 * c + k});
    }
  }
  for (std::int64_t b = 0; b < nb; ++b) {
    const auto& f = m.boundary_faces[b];
    keys.push_back({sorted3(f[0], f[1], f[2]), -(b + 1)});
  }
  std::sort(keys.begin(), keys.end(), [](const FaceKey& x, const FaceKey& y) {
    return x.nodes != y.nodes ? x.nodes < y.nodes : x.id > y.id;  // cell faces first
  });
  DualGraph g;
  g.neighbour.assign(static_cast<std::size_t>(nc), {-1, -1, -1, -1});
  g.boundary_cell.assign(static_cast<std::size_t>(nb), -1);
  std::size_t i = 0;
  auto describe = [&](const std::array<std::int64_t, 3>& n) {
    std::ostringstream os;
    os << "face with nodes (" << n[0] << ", " << n[1] << ", " << n[2] << ")";
    return os.str();
  };
  while (i < keys.size()) {
    std::size_t j = i;
    while (j < keys.size() && keys[j].nodes == keys[i].nodes) ++j;
    std::vector<std::int64_t> cells, bfaces;
    for (std::size_t q = i; q < j; ++q) (keys[q].id >= 0 ? cells : bfaces).push_back(keys[q].id);
    if (cells.size() > 2)
      throw std::runtime_error("mesh: " + describe(keys[i].nodes) + " is shared by more than two cells");
    if (cells.size() == 2) {
      if (!bfaces.empty())
        throw std::runtime_error("mesh: boundary " + describe(keys[i].nodes) + " lies between two cells");
      g.neighbour[cells[0] / 4][cells[0] % 4] = cells[1] / 4;
      g.neighbour[cells[1] / 4][cells[1] % 4] = cells[0] / 4;
    } else if (cells.size() == 1) {
      if (bfaces.empty())
        throw std::runtime_error("mesh: " + describe(keys[i].nodes) + " of cell " + std::to_string(cells[0] / 4) +
                                 " is on the boundary but in no physical group");
      if (bfaces.size() > 1)
        throw std::runtime_error("mesh: boundary " + describe(keys[i].nodes) + " is listed twice");
      g.boundary_cell[-bfaces[0] - 1] = cells[0] / 4;
    } else {
      throw std::runtime_error("mesh: boundary " + describe(keys[i].nodes) + " is not a face of any cell");
    }
    i = j;
  }
  return g;
}

}  // namespace rotorship::cfd::parallel
