#pragma once
// Repair of a mesh whose nodes are duplicated at one point.
//
// Gmsh 4.8's HXT, run on several threads, now and then leaves two copies of a
// node, each used by the cells on one side of it: a crack, which check_mesh
// reports as boundary faces in no group (seen on 2 of 4 runs of the 1.35M-cell
// hangar mesh on 2 threads). Two distinct nodes at one point are never right
// in a conforming mesh, so merging them is safe.

#include <cstddef>

#include "tet_mesh.hpp"

namespace rotorship::cfd::mesh {

/// Merges nodes at bit-identical positions (keeping the lowest index), then
/// drops nodes that no cell or boundary face uses, keeping the order of the
/// others. Returns the number of nodes merged away.
std::size_t merge_duplicate_nodes(TetMesh& mesh);

}  // namespace rotorship::cfd::mesh
