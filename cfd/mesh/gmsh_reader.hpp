#pragma once
// Reader of Gmsh meshes: MSH 4.1 (ASCII and binary) and MSH 2.2 (ASCII and
// binary), as specified in the Gmsh reference manual, section "MSH file format".
//
// Tetrahedra (element type 4) become cells, turned to positive volume.
// Triangles (type 2) on a physical surface become boundary faces carrying the
// physical group's name (its tag as text when the group has no name).
// Points, lines and triangles outside any physical surface are ignored; any
// other volume element (hexahedron, prism, pyramid, high-order tetrahedron) is
// an error, since the mesh would then not be tetrahedral.
// Node tags may be non-contiguous; nodes are renumbered 0-based, keeping only
// those that a cell or a boundary face uses, in the order of the file.

#include <filesystem>
#include <stdexcept>
#include <string>

#include "tet_mesh.hpp"

namespace rotorship::cfd::mesh {

/// A malformed or unsupported mesh file. what() reads
/// "FILE:line N: MESSAGE" (ASCII parts) or "FILE: byte offset N: MESSAGE" (binary).
class MeshFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

TetMesh read_gmsh(const std::filesystem::path& file);

}  // namespace rotorship::cfd::mesh
