#include "mesh_stats.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>

#include "tet_geometry.hpp"

namespace rotorship::cfd::mesh {

MeshStats mesh_stats(const TetMesh& m) {
  MeshStats s;
  s.cells = m.tets.size();
  s.nodes = m.nodes.size();
  s.boundary_faces = m.boundary_faces.size();
  for (const auto& n : m.group_names) s.groups.push_back({n, 0, 0.0});
  for (std::size_t f = 0; f < m.boundary_faces.size(); ++f) {
    const auto& b = m.boundary_faces[f];
    auto& g = s.groups.at(static_cast<std::size_t>(m.boundary_face_group.at(f)));
    ++g.faces;
    g.area += triangle_area(m.nodes[static_cast<std::size_t>(b[0])], m.nodes[static_cast<std::size_t>(b[1])],
                            m.nodes[static_cast<std::size_t>(b[2])]);
  }
  double vmin = std::numeric_limits<double>::max(), vmax = 0.0, qmin = 1.0, qsum = 0.0;
  for (std::size_t c = 0; c < m.tets.size(); ++c) {
    const double v = tet_volume(m, c);
    s.volume += v;
    vmin = std::min(vmin, std::abs(v));
    vmax = std::max(vmax, std::abs(v));
    const double q = tet_mean_ratio(m, c);
    qmin = std::min(qmin, q);
    qsum += q;
  }
  if (!m.tets.empty()) {
    s.min_cell_size = equivalent_edge(vmin);
    s.max_cell_size = equivalent_edge(vmax);
    s.min_quality = qmin;
    s.mean_quality = qsum / static_cast<double>(m.tets.size());
  }
  s.bytes = m.nodes.capacity() * sizeof(Point) + m.tets.capacity() * sizeof(m.tets[0]) +
            m.boundary_faces.capacity() * sizeof(m.boundary_faces[0]) + m.boundary_face_group.capacity() * sizeof(int);
  return s;
}

std::string MeshStats::to_string() const {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "cells %zu, nodes %zu, boundary faces %zu, volume %.6g m^3\n"
                "cell size (edge of the regular tet of equal volume) %.4g m .. %.4g m\n"
                "quality (mean ratio, 1 = regular) min %.4f, mean %.4f\n",
                cells, nodes, boundary_faces, volume, min_cell_size, max_cell_size, min_quality, mean_quality);
  std::string out = buf;
  for (const auto& g : groups) {
    std::snprintf(buf, sizeof buf, "  group %-12s %9zu faces  %12.6g m^2\n", g.name.c_str(), g.faces, g.area);
    out += buf;
  }
  return out;
}

}  // namespace rotorship::cfd::mesh
