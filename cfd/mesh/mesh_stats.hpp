#pragma once
// Summary numbers of a mesh, for logs and the rotorship-mesh tool: counts,
// faces and area per group, cell size range (edge of the regular tet of the
// same volume) and the worst mean-ratio quality.

#include <cstddef>
#include <string>
#include <vector>

#include "tet_mesh.hpp"

namespace rotorship::cfd::mesh {

struct GroupStats {
  std::string name;
  std::size_t faces = 0;
  double area = 0.0;  ///< m^2
};

struct MeshStats {
  std::size_t cells = 0, nodes = 0, boundary_faces = 0;
  std::vector<GroupStats> groups;
  double volume = 0.0;         ///< m^3, sum of cell volumes
  double min_cell_size = 0.0;  ///< m, equivalent_edge(min volume)
  double max_cell_size = 0.0;  ///< m
  double min_quality = 0.0;    ///< mean ratio, 1 = regular
  double mean_quality = 0.0;
  std::size_t bytes = 0;       ///< memory held by the TetMesh arrays

  /// Several lines: "cells 123456, nodes ..., groups: ground 1234 faces (9000 m^2), ...".
  std::string to_string() const;
};

MeshStats mesh_stats(const TetMesh& mesh);

}  // namespace rotorship::cfd::mesh
