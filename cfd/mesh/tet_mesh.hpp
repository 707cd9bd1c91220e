#pragma once
// A tetrahedral mesh as read from Gmsh or generated: nodes, cells, and the
// boundary faces with the name of the physical group each belongs to.
// This is the hand-over between cfd/mesh (readers, generators, checks) and the
// solver, which builds its own face/cell connectivity and partitions from it.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace rotorship::cfd::mesh {

using Point = std::array<double, 3>;

struct TetMesh {
  std::vector<Point> nodes;                         ///< m, Earth frame (x North, y East, z down)
  std::vector<std::array<std::int64_t, 4>> tets;    ///< node indices (0-based), positive volume orientation
  std::vector<std::array<std::int64_t, 3>> boundary_faces;  ///< node indices (0-based)
  std::vector<int> boundary_face_group;             ///< index into group_names, one per boundary face
  std::vector<std::string> group_names;             ///< physical-group names: "ground", "hangar", "farfield", ...
};

}  // namespace rotorship::cfd::mesh
