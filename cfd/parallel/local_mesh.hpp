#pragma once
// One rank's part of the mesh: its owned cells, one layer of ghost cells (the
// face neighbours owned by other ranks), the nodes they use and the boundary
// faces of the owned cells. Global ids travel with everything so that the
// finite-volume geometry is computed with the same arithmetic on every rank.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "cfd/mesh/tet_mesh.hpp"
#include "communicator.hpp"

namespace rotorship::cfd::parallel {

struct LocalMesh {
  std::int64_t global_cells = 0;
  std::int64_t n_owned = 0;
  std::vector<std::int64_t> cell_gid;              ///< owned (ascending), then ghosts (ascending)
  std::vector<int> ghost_owner;                    ///< rank owning each ghost
  std::vector<std::array<std::int32_t, 4>> tets;   ///< local node indices, global node order kept
  std::vector<mesh::Point> nodes;
  std::vector<std::int64_t> node_gid;
  std::vector<std::array<std::int32_t, 3>> boundary_faces;  ///< local node indices
  std::vector<int> boundary_face_group;
  std::vector<std::string> group_names;
};

/// Collective. Rank 0 passes the global mesh (others pass nullptr); it builds
/// the dual graph, partitions with METIS and sends each rank its part.
LocalMesh distribute_mesh(const mesh::TetMesh* global, const Communicator& comm);

}  // namespace rotorship::cfd::parallel
