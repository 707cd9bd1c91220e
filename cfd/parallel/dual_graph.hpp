#pragma once
// Face neighbours of every tetrahedron of a global mesh (its dual graph), and
// the cell that owns each boundary face. Face k of a tet is the triangle
// opposite its node k.

#include <array>
#include <cstdint>
#include <vector>

#include "cfd/mesh/tet_mesh.hpp"

namespace rotorship::cfd::parallel {

struct DualGraph {
  /// neighbour[c][k]: the cell across face k of cell c, or -1 on the boundary.
  std::vector<std::array<std::int64_t, 4>> neighbour;
  /// boundary_cell[b]: the cell that boundary face b belongs to.
  std::vector<std::int64_t> boundary_cell;
};

/// Matches faces by their sorted node triple. Throws if a face is shared by
/// more than two cells, if a boundary face matches no cell face, or if a cell
/// face on the boundary is in no group (names the cell and its nodes).
DualGraph build_dual_graph(const mesh::TetMesh& mesh);

}  // namespace rotorship::cfd::parallel
