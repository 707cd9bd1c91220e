#pragma once
// A structured box cut into tetrahedra: the mesh of the verification tests.
// Each hexahedron is split into 6 tetrahedra around its main diagonal (Kuhn
// subdivision), so neighbouring hexes share conforming faces.

#include <cstdint>

#include "tet_mesh.hpp"

namespace rotorship::cfd::mesh {

struct BoxMeshSpec {
  Point lower{0.0, 0.0, 0.0};
  Point upper{1.0, 1.0, 1.0};
  int nx = 4, ny = 4, nz = 4;
  /// Interior nodes moved by up to this fraction of the local spacing, each
  /// direction, uniformly at random (free-stream preservation tests).
  double perturbation = 0.0;
  std::uint64_t seed = 1;
};

/// Boundary groups: "x_min", "x_max", "y_min", "y_max", "z_min", "z_max".
/// With x North, y East, z down that is south, north, west, east, top (z_min,
/// the side farthest from the ground when z points down) and bottom.
TetMesh make_box_mesh(const BoxMeshSpec& spec);

}  // namespace rotorship::cfd::mesh
