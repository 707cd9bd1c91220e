#pragma once
// The mesh of a case: read from cfd.mesh.file, or generated and cached.
//
// A generated mesh is stored as cache_dir/<key>.msh (MSH 4.1 binary), where
// <key> is the FNV-1a 64 hash of the generation inputs (every field of
// MeshGenSpec but the thread count, doubles bit-exact; of a geometry file its
// content hash, not its path) and
// mesh_cache_key_version. Beside it, cache_dir/<key>.record says what made it
// and what it holds: the generator_fingerprint (rotorship's mesh format,
// Gmsh's version, the algorithm and options) and the SHA-256 of the .msh. Both
// files are written atomically (temp file + rename), the record last.
//
// The next call with the same inputs reads the .msh if the record is there,
// names this generator and matches the file's SHA-256 (a cache hit, logged);
// otherwise it says why (no record, another generator, a changed file) and
// generates the mesh again. With the default Delaunay algorithm generation is
// deterministic (mesh_generator.hpp: is_deterministic), so the cache only
// saves time: a fresh cache on any machine makes the same file, byte for byte.

#include <filesystem>
#include <string>
#include <vector>

#include "coupling/case/case_file.hpp"
#include "mesh_generator.hpp"
#include "tet_mesh.hpp"

namespace rotorship::cfd::mesh {

/// Bumped whenever the key's inputs or the entry's layout change, so that
/// older entries are not looked at. 2: the record file; version 1 entries were
/// HXT meshes that a fresh cache does not reproduce.
inline constexpr int mesh_cache_key_version = 2;

/// 16 hex digits identifying the mesh that `spec` generates.
std::string mesh_cache_key(const MeshGenSpec& spec);

/// What the record beside a cache entry says.
struct MeshCacheRecord {
  std::string key;        ///< the entry's key (its file name)
  std::string generator;  ///< generator_fingerprint of what made it
  std::string sha256;     ///< of the .msh file, hex, as sha256sum prints it
  std::size_t cells = 0, nodes = 0;
};

/// "key: ...\ngenerator: ...\nsha256: ...\ncells: ...\nnodes: ...\n" after a comment line.
std::string format_record(const MeshCacheRecord& r);

/// Parses format_record's text; throws std::runtime_error naming `where`, the
/// line and what is wrong.
MeshCacheRecord parse_record(const std::string& text, const std::string& where);

struct MeshSource {
  std::filesystem::path file;  ///< the file read (cfd.mesh.file or the cache entry)
  bool generated = false;      ///< generated now (no valid cache entry)
  bool cache_hit = false;
  /// Why an existing entry was not used (empty when there was none, or on a hit).
  std::string regenerated_because;
  std::string sha256;  ///< of `file` (cache entries only; empty for cfd.mesh.file)
};

/// Generates or reads from the cache; `source` says which happened.
TetMesh cached_mesh(const MeshGenSpec& spec, const std::filesystem::path& cache_dir, MeshSource* source = nullptr);

/// The case's mesh: cfd.mesh.file (relative to the case file) if given, else
/// cached_mesh(mesh_spec_from_case(c) with `threads`, cache_dir). A mesh file
/// together with cell_size, target_cells or refinement is a casefile::CaseError.
/// Call it on one rank: generation and the cache are not for concurrent use.
/// With `mapped_groups` (the cfd.boundaries groups), a case with a geometry
/// file is first checked against them (check_case_geometry).
TetMesh load_case_mesh(const casefile::CaseFile& c, const std::filesystem::path& cache_dir,
                       MeshSource* source = nullptr, int threads = 1,
                       const std::vector<std::string>* mapped_groups = nullptr);

}  // namespace rotorship::cfd::mesh
