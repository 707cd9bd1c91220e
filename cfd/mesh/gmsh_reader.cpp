#include "gmsh_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "tet_geometry.hpp"

namespace rotorship::cfd::mesh {
namespace {

// Nodes per element of the Gmsh element types (reference manual, "MSH file
// format", element types 1-31), needed to step over elements we do not keep.
int nodes_per_element(int type) {
  static constexpr int table[] = {0,  2,  3,  4,  4,  8,  6,  5,  3,  6,  9,  10, 27, 18, 14, 1,
                                  8,  20, 15, 13, 9,  10, 12, 15, 15, 21, 4,  5,  6,  20, 35, 56};
  if (type < 1 || type >= static_cast<int>(std::size(table))) return -1;
  return table[type];
}

constexpr int type_triangle = 2;
constexpr int type_tetrahedron = 4;

bool is_volume_type(int type) {
  // hexahedra, prisms, pyramids and high-order tetrahedra of types 5-7, 11-14, 17-19, 29-31
  return (type >= 5 && type <= 7) || (type >= 11 && type <= 14) || (type >= 17 && type <= 19) ||
         (type >= 29 && type <= 31);
}

/// A read position in the file's bytes, with errors that say where.
class Cursor {
 public:
  Cursor(std::string name, std::string bytes) : m_name(std::move(name)), m_buf(std::move(bytes)) {}

  [[noreturn]] void fail(const std::string& msg) const { fail_at(m_pos, msg); }
  [[noreturn]] void fail_at(std::size_t pos, const std::string& msg) const {
    std::ostringstream s;
    if (m_binary)
      s << m_name << ": byte offset " << pos << ": " << msg;
    else
      s << m_name << ":" << line_of(pos) << ": " << msg;
    throw MeshFileError(s.str());
  }

  void set_binary(bool b) { m_binary = b; }
  std::size_t pos() const { return m_pos; }
  bool at_end() {
    skip_ws();
    return m_pos >= m_buf.size();
  }

  void skip_ws() {
    while (m_pos < m_buf.size() && is_space(m_buf[m_pos])) ++m_pos;
  }

  /// Next whitespace-delimited token; `what` names what was expected.
  std::string_view token(std::string_view what) {
    skip_ws();
    if (m_pos >= m_buf.size()) fail("unexpected end of file (truncated?): expected " + std::string(what));
    const std::size_t b = m_pos;
    while (m_pos < m_buf.size() && !is_space(m_buf[m_pos])) ++m_pos;
    return std::string_view(m_buf).substr(b, m_pos - b);
  }

  template <class T>
  T number(std::string_view what) {
    skip_ws();
    const std::size_t at = m_pos;
    const std::string_view t = token(what);
    T v{};
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size())
      fail_at(at, "expected " + std::string(what) + ", found '" + std::string(t.substr(0, 40)) + "'");
    return v;
  }

  /// A double-quoted string (physical names).
  std::string quoted(std::string_view what) {
    skip_ws();
    if (m_pos >= m_buf.size() || m_buf[m_pos] != '"')
      fail("expected " + std::string(what) + " in double quotes");
    const std::size_t e = m_buf.find('"', m_pos + 1);
    const std::size_t nl = m_buf.find('\n', m_pos + 1);
    if (e == std::string::npos || (nl != std::string::npos && nl < e))
      fail("unterminated quoted " + std::string(what));
    std::string s = m_buf.substr(m_pos + 1, e - m_pos - 1);
    m_pos = e + 1;
    return s;
  }

  /// Skips to just after the end of the current line (binary data starts there).
  void skip_line() {
    const std::size_t nl = m_buf.find('\n', m_pos);
    m_pos = nl == std::string::npos ? m_buf.size() : nl + 1;
  }

  template <class T>
  T binary(std::string_view what) {
    if (m_pos + sizeof(T) > m_buf.size())
      fail_at(m_pos, "unexpected end of file (truncated?) in binary data: expected " + std::string(what));
    T v;
    std::memcpy(&v, m_buf.data() + m_pos, sizeof(T));
    m_pos += sizeof(T);
    return v;
  }
  void skip_bytes(std::size_t n, std::string_view what) {
    if (m_pos + n > m_buf.size())
      fail_at(m_pos, "unexpected end of file (truncated?) in binary data: expected " + std::string(what));
    m_pos += n;
  }

  void expect(std::string_view word) {
    skip_ws();
    const std::size_t at = m_pos;
    const bool was_binary = m_binary;
    m_binary = false;  // section markers are text: report their line
    if (m_pos >= m_buf.size()) fail("unexpected end of file (truncated?): expected " + std::string(word));
    const std::string_view t = token(word);
    if (t != word)
      fail_at(at, "expected " + std::string(word) + ", found '" + std::string(t.substr(0, 40)) + "'" +
                      (was_binary ? " (binary data longer or shorter than its counts say)" : ""));
  }

  /// Skips an unknown section up to and including its $End marker.
  void skip_section(std::string_view name) {
    const std::string end = "$End" + std::string(name.substr(1));
    const std::size_t at = m_buf.find(end, m_pos);
    if (at == std::string::npos) fail("section " + std::string(name) + " has no " + end + " (truncated?)");
    m_pos = at + end.size();
  }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }
  int line_of(std::size_t pos) const {
    pos = std::min(pos, m_buf.size());
    return 1 + static_cast<int>(std::count(m_buf.begin(), m_buf.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
  }

  std::string m_name;
  std::string m_buf;
  std::size_t m_pos = 0;
  bool m_binary = false;
};

/// Node tag -> index in file order; dense when the tags are, sorted otherwise.
class NodeIndex {
 public:
  void build(std::vector<std::pair<std::uint64_t, std::int64_t>> pairs) {
    std::uint64_t max_tag = 0;
    for (const auto& p : pairs) max_tag = std::max(max_tag, p.first);
    m_dense.clear();
    m_sorted.clear();
    if (max_tag <= 8 * pairs.size() + 1024) {
      m_dense.assign(max_tag + 1, -1);
      for (const auto& p : pairs) {
        if (m_dense[p.first] >= 0) m_duplicate = p.first;
        m_dense[p.first] = p.second;
      }
    } else {
      std::sort(pairs.begin(), pairs.end());
      for (std::size_t i = 1; i < pairs.size(); ++i)
        if (pairs[i].first == pairs[i - 1].first) m_duplicate = pairs[i].first;
      m_sorted = std::move(pairs);
    }
  }
  std::optional<std::uint64_t> duplicate() const { return m_duplicate; }
  std::int64_t find(std::uint64_t tag) const {
    if (!m_dense.empty() || m_sorted.empty()) return tag < m_dense.size() ? m_dense[tag] : -1;
    const auto it = std::lower_bound(m_sorted.begin(), m_sorted.end(), std::make_pair(tag, std::int64_t{-1}));
    return it != m_sorted.end() && it->first == tag ? it->second : -1;
  }

 private:
  std::vector<std::int64_t> m_dense;
  std::vector<std::pair<std::uint64_t, std::int64_t>> m_sorted;
  std::optional<std::uint64_t> m_duplicate;
};

/// What the sections deliver, in file order; turned into a TetMesh at the end.
struct RawMesh {
  std::map<std::pair<int, int>, std::string> physical_names;  // (dim, tag) -> name
  std::map<int, std::vector<int>> surface_physicals;          // MSH4 surface entity -> physical tags
  std::vector<Point> nodes;
  std::vector<std::pair<std::uint64_t, std::int64_t>> node_tags;
  NodeIndex index;
  bool nodes_read = false;
  // elements, with node *tags* until resolved
  std::vector<std::array<std::uint64_t, 4>> tets;
  std::vector<std::size_t> tet_where;
  std::vector<std::array<std::uint64_t, 3>> faces;
  std::vector<int> face_physical;
  std::vector<std::size_t> face_where;
};

class Reader {
 public:
  Reader(const std::filesystem::path& file, std::string bytes) : m_c(file.string(), std::move(bytes)) {}

  TetMesh read() {
    if (m_c.at_end()) m_c.fail("empty file: expected $MeshFormat");
    m_c.expect("$MeshFormat");
    read_format();
    while (!m_c.at_end()) {
      const std::size_t at = m_c.pos();
      const std::string name(m_c.token("a section name"));
      if (name.empty() || name[0] != '$') m_c.fail_at(at, "expected a section name ($Nodes, $Elements, ...), found '" + name.substr(0, 40) + "'");
      if (name == "$PhysicalNames") read_physical_names();
      else if (name == "$Entities" && m_v4) read_entities();
      else if (name == "$PartitionedEntities") m_c.fail_at(at, "partitioned meshes are not supported: save the mesh unpartitioned");
      else if (name == "$Nodes") m_v4 ? read_nodes4() : read_nodes2();
      else if (name == "$Elements") m_v4 ? read_elements4() : read_elements2();
      else m_c.skip_section(name);
    }
    if (!m_raw.nodes_read) m_c.fail("no $Nodes section");
    if (!m_elements_read) m_c.fail("no $Elements section");
    return assemble();
  }

 private:
  void read_format() {
    m_c.skip_ws();
    const std::size_t at = m_c.pos();
    const std::string version(m_c.token("the MSH version"));
    if (version == "4.1") m_v4 = true;
    else if (version == "2.2" || version == "2.1" || version == "2") m_v4 = false;
    else m_c.fail_at(at, "unsupported MSH version '" + version + "': expected 4.1 or 2.2 (re-save with Gmsh's Mesh.MshFileVersion = 4.1)");
    const int file_type = m_c.number<int>("the file type (0 ASCII, 1 binary)");
    if (file_type != 0 && file_type != 1) m_c.fail("file type must be 0 (ASCII) or 1 (binary), found " + std::to_string(file_type));
    const std::size_t ds_at = m_c.pos();
    const int data_size = m_c.number<int>("the data size");
    m_binary = file_type == 1;
    if (m_binary) {
      if (data_size != 8) m_c.fail_at(ds_at, "binary data size " + std::to_string(data_size) + " is not supported: expected 8");
      m_c.skip_line();
      m_c.set_binary(true);
      const int one = m_c.binary<int>("the endianness marker (int 1)");
      if (one != 1) m_c.fail("the endianness marker is not 1: the file was written on a machine of the other byte order");
      m_c.set_binary(false);
    }
    m_c.expect("$EndMeshFormat");
  }

  void read_physical_names() {
    const auto n = m_c.number<long>("the number of physical names");
    for (long i = 0; i < n; ++i) {
      const int dim = m_c.number<int>("a physical dimension");
      const int tag = m_c.number<int>("a physical tag");
      m_raw.physical_names[{dim, tag}] = m_c.quoted("physical name");
    }
    m_c.expect("$EndPhysicalNames");
  }

  // MSH 4.1 $Entities: points, curves, surfaces, volumes with their physical tags.
  void read_entities() {
    begin_block();
    std::array<std::uint64_t, 4> count{};
    for (auto& c : count) c = get_size("an entity count");
    for (int dim = 0; dim < 4; ++dim)
      for (std::uint64_t i = 0; i < count[dim]; ++i) {
        const int tag = get_int("an entity tag");
        for (int k = 0; k < (dim == 0 ? 3 : 6); ++k) get_double("an entity bounding-box coordinate");
        const std::uint64_t nphys = get_size("a number of physical tags");
        std::vector<int> phys;
        for (std::uint64_t k = 0; k < nphys; ++k) phys.push_back(get_int("a physical tag"));
        if (dim == 2) m_raw.surface_physicals[tag] = std::move(phys);
        if (dim > 0) {
          const std::uint64_t nb = get_size("a number of bounding entities");
          for (std::uint64_t k = 0; k < nb; ++k) get_int("a bounding entity tag");
        }
      }
    end_block("$EndEntities");
  }

  void read_nodes4() {
    begin_block();
    const std::uint64_t nblocks = get_size("the number of node blocks");
    const std::uint64_t nnodes = get_size("the number of nodes");
    get_size("the minimum node tag");
    get_size("the maximum node tag");
    m_raw.nodes.reserve(nnodes);
    m_raw.node_tags.reserve(nnodes);
    for (std::uint64_t b = 0; b < nblocks; ++b) {
      const int dim = get_int("the entity dimension of a node block");
      get_int("the entity tag of a node block");
      const int parametric = get_int("the parametric flag of a node block");
      const std::uint64_t n = get_size("the number of nodes in a block");
      const std::size_t first = m_raw.node_tags.size();
      for (std::uint64_t i = 0; i < n; ++i)
        m_raw.node_tags.emplace_back(get_size("a node tag"), static_cast<std::int64_t>(first + i));
      const int extra = parametric ? dim : 0;
      for (std::uint64_t i = 0; i < n; ++i) {
        Point p{get_double("a node x"), get_double("a node y"), get_double("a node z")};
        for (int k = 0; k < extra; ++k) get_double("a node parametric coordinate");
        m_raw.nodes.push_back(p);
      }
    }
    if (m_raw.nodes.size() != nnodes)
      m_c.fail("the node blocks hold " + std::to_string(m_raw.nodes.size()) + " nodes, the header says " + std::to_string(nnodes));
    end_block("$EndNodes");
    finish_nodes();
  }

  void read_elements4() {
    begin_block();
    const std::uint64_t nblocks = get_size("the number of element blocks");
    get_size("the number of elements");
    get_size("the minimum element tag");
    get_size("the maximum element tag");
    for (std::uint64_t b = 0; b < nblocks; ++b) {
      const std::size_t at = here();
      const int dim = get_int("the entity dimension of an element block");
      const int entity = get_int("the entity tag of an element block");
      const int type = get_int("the element type of a block");
      const std::uint64_t n = get_size("the number of elements in a block");
      const int k = nodes_per_element(type);
      if (k < 0) m_c.fail_at(at, "unknown element type " + std::to_string(type));
      if (is_volume_type(type))
        m_c.fail_at(at, "element type " + std::to_string(type) + " (not a linear tetrahedron) in volume " +
                            std::to_string(entity) + ": only tetrahedral meshes (type 4) are supported");
      int physical = -1;
      if (type == type_triangle && dim == 2) {
        const auto it = m_raw.surface_physicals.find(entity);
        if (it != m_raw.surface_physicals.end() && !it->second.empty()) {
          if (it->second.size() > 1)
            m_c.fail_at(at, "surface " + std::to_string(entity) + " belongs to " + std::to_string(it->second.size()) +
                                " physical groups: a boundary face must have exactly one");
          physical = it->second.front();
        }
      }
      for (std::uint64_t i = 0; i < n; ++i) {
        const std::size_t where = here();
        get_size("an element tag");
        if (type == type_tetrahedron) {
          std::array<std::uint64_t, 4> t{};
          for (auto& v : t) v = get_size("a tetrahedron node tag");
          m_raw.tets.push_back(t);
          m_raw.tet_where.push_back(where);
        } else if (type == type_triangle && physical >= 0) {
          std::array<std::uint64_t, 3> f{};
          for (auto& v : f) v = get_size("a triangle node tag");
          m_raw.faces.push_back(f);
          m_raw.face_physical.push_back(physical);
          m_raw.face_where.push_back(where);
        } else if (m_binary) {
          m_c.skip_bytes(static_cast<std::size_t>(k) * 8, "element node tags");
        } else {
          for (int j = 0; j < k; ++j) get_size("an element node tag");
        }
      }
    }
    end_block("$EndElements");
    m_elements_read = true;
  }

  // MSH 2.2 $Nodes: count, then "tag x y z" (binary: int tag, 3 doubles).
  void read_nodes2() {
    const auto n = m_c.number<std::uint64_t>("the number of nodes");
    if (m_binary) {
      m_c.skip_line();
      m_c.set_binary(true);
    }
    m_raw.nodes.reserve(n);
    for (std::uint64_t i = 0; i < n; ++i) {
      const std::uint64_t tag = m_binary ? static_cast<std::uint64_t>(m_c.binary<int>("a node tag"))
                                         : m_c.number<std::uint64_t>("a node tag");
      m_raw.node_tags.emplace_back(tag, static_cast<std::int64_t>(i));
      m_raw.nodes.push_back({get_double("a node x"), get_double("a node y"), get_double("a node z")});
    }
    m_c.set_binary(false);
    m_c.expect("$EndNodes");
    finish_nodes();
  }

  // MSH 2.2 $Elements: "tag type ntags tags... nodes..." where tags[0] is the
  // physical tag (0: none). Binary: blocks of (type, count, ntags) headers.
  void read_elements2() {
    const auto n = m_c.number<std::uint64_t>("the number of elements");
    if (m_binary) {
      m_c.skip_line();
      m_c.set_binary(true);
    }
    std::uint64_t done = 0;
    while (done < n) {
      const std::size_t at = here();
      int type = 0, ntags = 0;
      std::uint64_t follow = 1;
      if (m_binary) {
        type = m_c.binary<int>("an element type");
        follow = static_cast<std::uint64_t>(m_c.binary<int>("an element count"));
        ntags = m_c.binary<int>("a number of element tags");
        if (follow == 0 || follow > n - done) m_c.fail_at(at, "element block of " + std::to_string(follow) + " elements overruns the count " + std::to_string(n));
      }
      for (std::uint64_t e = 0; e < follow; ++e) {
        const std::size_t where = here();
        get_int("an element tag");
        if (!m_binary) {
          type = m_c.number<int>("an element type");
          ntags = m_c.number<int>("a number of element tags");
        }
        const int k = nodes_per_element(type);
        if (k < 0) m_c.fail_at(where, "unknown element type " + std::to_string(type));
        if (is_volume_type(type))
          m_c.fail_at(where, "element type " + std::to_string(type) + " (not a linear tetrahedron): only tetrahedral meshes (type 4) are supported");
        if (ntags < 0) m_c.fail_at(where, "negative number of element tags");
        int physical = 0;
        for (int t = 0; t < ntags; ++t) {
          const int v = get_int("an element tag value");
          if (t == 0) physical = v;
        }
        if (type == type_tetrahedron) {
          std::array<std::uint64_t, 4> t{};
          for (auto& v : t) v = static_cast<std::uint64_t>(get_int("a tetrahedron node tag"));
          m_raw.tets.push_back(t);
          m_raw.tet_where.push_back(where);
        } else if (type == type_triangle && physical > 0) {
          std::array<std::uint64_t, 3> f{};
          for (auto& v : f) v = static_cast<std::uint64_t>(get_int("a triangle node tag"));
          m_raw.faces.push_back(f);
          m_raw.face_physical.push_back(physical);
          m_raw.face_where.push_back(where);
        } else {
          for (int j = 0; j < k; ++j) get_int("an element node tag");
        }
      }
      done += follow;
    }
    m_c.set_binary(false);
    m_c.expect("$EndElements");
    m_elements_read = true;
  }

  void finish_nodes() {
    m_raw.index.build(std::move(m_raw.node_tags));
    if (const auto d = m_raw.index.duplicate()) m_c.fail("node tag " + std::to_string(*d) + " appears twice in $Nodes");
    m_raw.nodes_read = true;
  }

  TetMesh assemble() {
    TetMesh m;
    // Resolve tags to file-order indices, then keep the used nodes in file order.
    auto resolve = [&](std::uint64_t tag, std::size_t where, const char* what) {
      const std::int64_t raw = m_raw.index.find(tag);
      if (raw < 0) {
        m_c.set_binary(m_binary);
        m_c.fail_at(where, std::string(what) + " uses node tag " + std::to_string(tag) + ", which is not in $Nodes");
      }
      return raw;
    };
    std::vector<char> used(m_raw.nodes.size(), 0);
    for (std::size_t i = 0; i < m_raw.tets.size(); ++i)
      for (auto& v : m_raw.tets[i]) {
        v = static_cast<std::uint64_t>(resolve(v, m_raw.tet_where[i], "a tetrahedron"));
        used[v] = 1;
      }
    for (std::size_t i = 0; i < m_raw.faces.size(); ++i)
      for (auto& v : m_raw.faces[i]) {
        v = static_cast<std::uint64_t>(resolve(v, m_raw.face_where[i], "a boundary triangle"));
        used[v] = 1;
      }
    std::vector<std::int64_t> renumber(m_raw.nodes.size(), -1);
    for (std::size_t i = 0; i < used.size(); ++i)
      if (used[i]) {
        renumber[i] = static_cast<std::int64_t>(m.nodes.size());
        m.nodes.push_back(m_raw.nodes[i]);
      }
    m.tets.reserve(m_raw.tets.size());
    for (std::size_t i = 0; i < m_raw.tets.size(); ++i) {
      std::array<std::int64_t, 4> t{};
      for (int k = 0; k < 4; ++k) t[k] = renumber[m_raw.tets[i][k]];
      if (signed_volume6(m.nodes[t[0]], m.nodes[t[1]], m.nodes[t[2]], m.nodes[t[3]]) < 0.0) std::swap(t[2], t[3]);
      m.tets.push_back(t);
    }
    // Groups in ascending physical tag, only those that hold faces.
    std::map<int, int> group_of;
    for (int p : m_raw.face_physical) group_of.emplace(p, 0);
    for (auto& [tag, g] : group_of) {
      g = static_cast<int>(m.group_names.size());
      const auto it = m_raw.physical_names.find({2, tag});
      m.group_names.push_back(it != m_raw.physical_names.end() ? it->second : std::to_string(tag));
    }
    m.boundary_faces.reserve(m_raw.faces.size());
    for (std::size_t i = 0; i < m_raw.faces.size(); ++i) {
      std::array<std::int64_t, 3> f{};
      for (int k = 0; k < 3; ++k) f[k] = renumber[m_raw.faces[i][k]];
      m.boundary_faces.push_back(f);
      m.boundary_face_group.push_back(group_of.at(m_raw.face_physical[i]));
    }
    return m;
  }

  /// Position of the next value (after white space in ASCII), for messages.
  std::size_t here() {
    if (!m_binary) m_c.skip_ws();
    return m_c.pos();
  }

  // ASCII or binary scalar reads of MSH 4.1 blocks.
  void begin_block() {
    if (m_binary) {
      m_c.skip_line();
      m_c.set_binary(true);
    }
  }
  void end_block(std::string_view end) {
    m_c.set_binary(false);
    m_c.expect(end);
  }
  int get_int(std::string_view what) { return m_binary ? m_c.binary<int>(what) : m_c.number<int>(what); }
  std::uint64_t get_size(std::string_view what) {
    return m_binary ? m_c.binary<std::uint64_t>(what) : m_c.number<std::uint64_t>(what);
  }
  double get_double(std::string_view what) { return m_binary ? m_c.binary<double>(what) : m_c.number<double>(what); }

  Cursor m_c;
  RawMesh m_raw;
  bool m_v4 = true;
  bool m_binary = false;
  bool m_elements_read = false;
};

}  // namespace

TetMesh read_gmsh(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw MeshFileError(file.string() + ": cannot open the mesh file for reading");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw MeshFileError(file.string() + ": read error");
  return Reader(file, std::move(bytes)).read();
}

}  // namespace rotorship::cfd::mesh
