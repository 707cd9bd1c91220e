#include "gmsh_writer.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace rotorship::cfd::mesh {
namespace {

class MshOut {
 public:
  MshOut(std::ofstream& out, bool binary) : m_out(out), m_binary(binary) {}
  void text(const std::string& s) { m_out << s; }
  void i32(int v) { m_binary ? raw(v) : word(std::to_string(v)); }
  void u64(std::uint64_t v) { m_binary ? raw(v) : word(std::to_string(v)); }
  void f64(double v) {
    if (m_binary) return raw(v);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    word(buf);
  }
  /// End of one ASCII record (a no-op in binary).
  void eol() {
    if (!m_binary) {
      m_out << '\n';
      m_first = true;
    }
  }

 private:
  template <class T>
  void raw(T v) {
    m_out.write(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void word(const std::string& s) {
    if (!m_first) m_out << ' ';
    m_out << s;
    m_first = false;
  }
  std::ofstream& m_out;
  bool m_binary;
  bool m_first = true;
};

void write_body(const TetMesh& m, std::ofstream& out, bool binary) {
  MshOut w(out, binary);
  const int ngroups = static_cast<int>(m.group_names.size());
  w.text("$MeshFormat\n4.1 " + std::string(binary ? "1" : "0") + " 8\n");
  if (binary) {
    const int one = 1;
    out.write(reinterpret_cast<const char*>(&one), sizeof one);
    w.text("\n");
  }
  w.text("$EndMeshFormat\n$PhysicalNames\n" + std::to_string(ngroups) + "\n");
  for (int g = 0; g < ngroups; ++g) {
    const std::string& name = m.group_names[static_cast<std::size_t>(g)];
    if (name.find('"') != std::string::npos || name.find('\n') != std::string::npos)
      throw std::invalid_argument("write_gmsh: group name '" + name + "' contains a quote or newline");
    w.text("2 " + std::to_string(g + 1) + " \"" + name + "\"\n");
  }
  w.text("$EndPhysicalNames\n");

  // Bounding box of everything, given to every entity (readers do not rely on it).
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  if (!m.nodes.empty())
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::numeric_limits<double>::max();
      hi[d] = std::numeric_limits<double>::lowest();
    }
  for (const auto& p : m.nodes)
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], p[d]);
      hi[d] = std::max(hi[d], p[d]);
    }
  w.text("$Entities\n");
  w.u64(0), w.u64(0), w.u64(static_cast<std::uint64_t>(ngroups)), w.u64(1), w.eol();
  for (int g = 0; g < ngroups; ++g) {
    w.i32(g + 1);
    for (int d = 0; d < 3; ++d) w.f64(lo[d]);
    for (int d = 0; d < 3; ++d) w.f64(hi[d]);
    w.u64(1), w.i32(g + 1), w.u64(0), w.eol();
  }
  w.i32(1);
  for (int d = 0; d < 3; ++d) w.f64(lo[d]);
  for (int d = 0; d < 3; ++d) w.f64(hi[d]);
  w.u64(0), w.u64(static_cast<std::uint64_t>(ngroups));
  for (int g = 0; g < ngroups; ++g) w.i32(g + 1);
  w.eol();
  if (binary) w.text("\n");
  w.text("$EndEntities\n$Nodes\n");
  const std::uint64_t nn = m.nodes.size();
  w.u64(1), w.u64(nn), w.u64(nn ? 1 : 0), w.u64(nn), w.eol();
  w.i32(3), w.i32(1), w.i32(0), w.u64(nn), w.eol();
  for (std::uint64_t i = 0; i < nn; ++i) w.u64(i + 1), w.eol();
  for (const auto& p : m.nodes) w.f64(p[0]), w.f64(p[1]), w.f64(p[2]), w.eol();
  if (binary) w.text("\n");
  w.text("$EndNodes\n$Elements\n");

  std::vector<std::vector<std::size_t>> faces_of(static_cast<std::size_t>(ngroups));
  for (std::size_t f = 0; f < m.boundary_faces.size(); ++f) {
    const int g = m.boundary_face_group.at(f);
    if (g < 0 || g >= ngroups)
      throw std::invalid_argument("write_gmsh: boundary face " + std::to_string(f) + " has group index " +
                                  std::to_string(g) + ", outside the " + std::to_string(ngroups) + " group names");
    faces_of[static_cast<std::size_t>(g)].push_back(f);
  }
  const std::uint64_t ne = m.boundary_faces.size() + m.tets.size();
  w.u64(static_cast<std::uint64_t>(ngroups) + 1), w.u64(ne), w.u64(ne ? 1 : 0), w.u64(ne), w.eol();
  std::uint64_t tag = 1;
  for (int g = 0; g < ngroups; ++g) {
    const auto& list = faces_of[static_cast<std::size_t>(g)];
    w.i32(2), w.i32(g + 1), w.i32(2), w.u64(list.size()), w.eol();
    for (std::size_t f : list) {
      w.u64(tag++);
      for (auto v : m.boundary_faces[f]) w.u64(static_cast<std::uint64_t>(v) + 1);
      w.eol();
    }
  }
  w.i32(3), w.i32(1), w.i32(4), w.u64(m.tets.size()), w.eol();
  for (const auto& t : m.tets) {
    w.u64(tag++);
    for (auto v : t) w.u64(static_cast<std::uint64_t>(v) + 1);
    w.eol();
  }
  if (binary) w.text("\n");
  w.text("$EndElements\n");
}

}  // namespace

void write_gmsh(const TetMesh& mesh, const std::filesystem::path& file, MshEncoding encoding) {
  const std::filesystem::path dir = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  std::string tmp_name(1, '.');
  tmp_name.append(file.filename().string()).append(1, '.').append(std::to_string(::getpid())).append(".tmp");
  const std::filesystem::path tmp = dir / tmp_name;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("write_gmsh: cannot open '" + tmp.string() + "' for writing");
    try {
      write_body(mesh, out, encoding == MshEncoding::binary);
    } catch (...) {
      out.close();
      std::filesystem::remove(tmp);
      throw;
    }
    out.close();
    if (!out) {
      std::filesystem::remove(tmp);
      throw std::runtime_error("write_gmsh: error writing '" + tmp.string() + "' (disk full?)");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    std::filesystem::remove(tmp);
    throw std::runtime_error("write_gmsh: cannot rename '" + tmp.string() + "' to '" + file.string() + "': " + ec.message());
  }
}

}  // namespace rotorship::cfd::mesh
