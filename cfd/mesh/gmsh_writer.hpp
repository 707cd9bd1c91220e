#pragma once
// Writer of a TetMesh as Gmsh MSH 4.1 (binary by default, or ASCII), readable
// by read_gmsh, Gmsh and ParaView. One surface entity per boundary group
// (physical surface named after the group, tag = group index + 1) and one
// volume entity holding every node and tetrahedron. Nodes and cells keep
// their order; boundary faces are written group by group. The file is written
// atomically: to ".<name>.<pid>.tmp" in the same directory, then renamed.

#include <filesystem>

#include "tet_mesh.hpp"

namespace rotorship::cfd::mesh {

enum class MshEncoding { binary, ascii };

void write_gmsh(const TetMesh& mesh, const std::filesystem::path& file, MshEncoding encoding = MshEncoding::binary);

}  // namespace rotorship::cfd::mesh
