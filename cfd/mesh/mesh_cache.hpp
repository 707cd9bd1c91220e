#pragma once
// The mesh of a case: read from cfd.mesh.file, or generated and cached.
//
// A generated mesh is stored as cache_dir/<key>.msh (MSH 4.1 binary, written
// atomically), where <key> is the FNV-1a 64 hash of the generation inputs
// (every field of MeshGenSpec but the thread count, doubles bit-exact), the
// cache format version and the Gmsh version. The next call with the same
// inputs reads that file (a cache hit, logged): HXT is not deterministic from
// run to run, so the cache is also what makes repeated runs use one mesh.

#include <filesystem>
#include <string>

#include "coupling/case/case_file.hpp"
#include "mesh_generator.hpp"
#include "tet_mesh.hpp"

namespace rotorship::cfd::mesh {

/// Bumped whenever generation changes the mesh it makes from the same inputs.
inline constexpr int mesh_cache_format_version = 1;

/// 16 hex digits identifying the mesh that `spec` generates.
std::string mesh_cache_key(const MeshGenSpec& spec);

struct MeshSource {
  std::filesystem::path file;  ///< the file read (cfd.mesh.file or the cache entry)
  bool generated = false;      ///< generated now (a cache miss)
  bool cache_hit = false;
};

/// Generates or reads from the cache; `source` says which happened.
TetMesh cached_mesh(const MeshGenSpec& spec, const std::filesystem::path& cache_dir, MeshSource* source = nullptr);

/// The case's mesh: cfd.mesh.file (relative to the case file) if given, else
/// cached_mesh(mesh_spec_from_case(c) with `threads`, cache_dir). A mesh file
/// together with cell_size, target_cells or refinement is a casefile::CaseError.
/// Call it on one rank: generation and the cache are not for concurrent use.
TetMesh load_case_mesh(const casefile::CaseFile& c, const std::filesystem::path& cache_dir,
                       MeshSource* source = nullptr, int threads = 1);

}  // namespace rotorship::cfd::mesh
