#include "merge_nodes.hpp"

#include <algorithm>
#include <vector>

namespace rotorship::cfd::mesh {

std::size_t merge_duplicate_nodes(TetMesh& m) {
  std::vector<std::int64_t> order(m.nodes.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::int64_t>(i);
  std::sort(order.begin(), order.end(), [&](std::int64_t a, std::int64_t b) {
    return m.nodes[static_cast<std::size_t>(a)] < m.nodes[static_cast<std::size_t>(b)] ||
           (m.nodes[static_cast<std::size_t>(a)] == m.nodes[static_cast<std::size_t>(b)] && a < b);
  });
  std::vector<std::int64_t> target(m.nodes.size());
  std::size_t merged = 0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const auto i = static_cast<std::size_t>(order[k]);
    if (k > 0 && m.nodes[i] == m.nodes[static_cast<std::size_t>(order[k - 1])]) {
      target[i] = target[static_cast<std::size_t>(order[k - 1])];
      ++merged;
    } else {
      target[i] = static_cast<std::int64_t>(i);
    }
  }
  if (merged == 0) return 0;
  std::vector<char> used(m.nodes.size(), 0);
  for (auto& t : m.tets)
    for (auto& v : t) used[static_cast<std::size_t>(v = target[static_cast<std::size_t>(v)])] = 1;
  for (auto& f : m.boundary_faces)
    for (auto& v : f) used[static_cast<std::size_t>(v = target[static_cast<std::size_t>(v)])] = 1;
  std::vector<std::int64_t> renumber(m.nodes.size(), -1);
  std::vector<Point> nodes;
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    if (used[i]) {
      renumber[i] = static_cast<std::int64_t>(nodes.size());
      nodes.push_back(m.nodes[i]);
    }
  m.nodes = std::move(nodes);
  for (auto& t : m.tets)
    for (auto& v : t) v = renumber[static_cast<std::size_t>(v)];
  for (auto& f : m.boundary_faces)
    for (auto& v : f) v = renumber[static_cast<std::size_t>(v)];
  return merged;
}

}  // namespace rotorship::cfd::mesh
