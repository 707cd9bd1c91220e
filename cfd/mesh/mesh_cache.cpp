#include "mesh_cache.hpp"

#include <gmsh.h>
#include <spdlog/spdlog.h>

#include <bit>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "gmsh_reader.hpp"
#include "gmsh_writer.hpp"
#include "mesh_keys.hpp"

namespace rotorship::cfd::mesh {
namespace {

/// FNV-1a 64 (Fowler, Noll, Vo): h = (h ^ byte) * 1099511628211, from 14695981039346656037.
class Fnv1a {
 public:
  void bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) m_h = (m_h ^ b[i]) * 1099511628211ull;
  }
  void text(const std::string& s) {
    const std::uint64_t n = s.size();
    bytes(&n, sizeof n);
    bytes(s.data(), s.size());
  }
  void number(double v) {
    const auto u = std::bit_cast<std::uint64_t>(v == 0.0 ? 0.0 : v);  // -0 and +0 alike
    bytes(&u, sizeof u);
  }
  void integer(std::int64_t v) { bytes(&v, sizeof v); }
  std::uint64_t value() const { return m_h; }

 private:
  std::uint64_t m_h = 14695981039346656037ull;
};

std::shared_ptr<spdlog::logger> log() {
  auto l = spdlog::get("cfd.mesh");
  return l ? l : spdlog::default_logger();
}

}  // namespace

std::string mesh_cache_key(const MeshGenSpec& s) {
  Fnv1a h;
  h.text("rotorship-mesh");
  h.integer(mesh_cache_format_version);
  h.text(GMSH_API_VERSION);
  for (double v : {s.x_min, s.x_max, s.y_min, s.y_max, s.height, s.cell_size, s.size_gradient}) h.number(v);
  h.integer(s.target_cells);
  h.integer(static_cast<int>(s.algorithm));
  h.integer(static_cast<std::int64_t>(s.boxes.size()));
  for (const auto& b : s.boxes) {
    h.text(b.group);
    for (double v : {b.x_min, b.x_max, b.y_min, b.y_max, b.height}) h.number(v);
  }
  h.integer(static_cast<std::int64_t>(s.refinements.size()));
  for (const auto& r : s.refinements) {
    for (double v : r.center) h.number(v);
    for (double v : r.half_size) h.number(v);
    h.number(r.cell_size);
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h.value()));
  return buf;
}

TetMesh cached_mesh(const MeshGenSpec& spec, const std::filesystem::path& cache_dir, MeshSource* source) {
  validate(spec);
  const std::filesystem::path file = cache_dir / (mesh_cache_key(spec) + ".msh");
  MeshSource src;
  src.file = file;
  if (std::filesystem::exists(file)) {
    src.cache_hit = true;
    TetMesh m = read_gmsh(file);
    log()->info("mesh: cache hit {} ({} cells)", file.string(), m.tets.size());
    if (source) *source = src;
    return m;
  }
  std::filesystem::create_directories(cache_dir);
  log()->info("mesh: generating ({} cache entry {})", spec.algorithm == Algorithm3D::hxt ? "HXT" : "Delaunay", file.string());
  const auto t0 = std::chrono::steady_clock::now();
  MeshGenReport report;
  TetMesh m = generate_mesh(spec, &report);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  log()->info("mesh: {} cells in {:.2f} s (3-D {:.2f} s, size scale {:.4f}, {} pass{}, {} rejected, {} duplicate nodes merged)",
              m.tets.size(), seconds, report.seconds_3d, report.size_scale, report.passes, report.passes == 1 ? "" : "es",
              report.rejected_passes, report.merged_nodes);
  write_gmsh(m, file, MshEncoding::binary);
  src.generated = true;
  if (source) *source = src;
  return m;
}

TetMesh load_case_mesh(const casefile::CaseFile& c, const std::filesystem::path& cache_dir, MeshSource* source,
                       int threads) {
  if (case_reads_mesh_file(c)) {
    // A mesh file and generation settings together: one of them would be ignored.
    std::vector<std::string> conflicting;
    for (const char* key : {"cfd.mesh.cell_size", "cfd.mesh.target_cells"})
      if (c.has(key)) conflicting.push_back(key);
    if (!c.items("cfd.mesh.refinement").empty()) conflicting.push_back("cfd.mesh.refinement");
    if (!conflicting.empty()) {
      std::vector<casefile::CaseProblem> problems;
      for (const auto& key : conflicting) {
        casefile::CaseProblem p;
        p.file = c.path().string();
        const std::string where = c.where(key);
        const auto colon = where.find(':', p.file.size());
        if (colon != std::string::npos) {
          try {
            p.line = std::stoi(where.substr(colon + 1));
          } catch (...) {
          }
        }
        p.key = key;
        p.message = "is a mesh generation setting, but cfd.mesh.file names a mesh to read: remove one of them";
        problems.push_back(std::move(p));
      }
      throw casefile::CaseError(std::move(problems));
    }
    std::filesystem::path file = c.text("cfd.mesh.file");
    if (file.is_relative()) file = c.path().parent_path() / file;
    if (!std::filesystem::exists(file))
      throw std::runtime_error(c.where("cfd.mesh.file") + ": mesh file '" + file.string() + "' does not exist");
    log()->info("mesh: reading {}", file.string());
    MeshSource src;
    src.file = file;
    if (source) *source = src;
    return read_gmsh(file);
  }
  MeshGenSpec spec = mesh_spec_from_case(c);
  spec.threads = threads;
  return cached_mesh(spec, cache_dir, source);
}

}  // namespace rotorship::cfd::mesh
