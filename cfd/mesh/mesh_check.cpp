#include "mesh_check.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "tet_geometry.hpp"

namespace rotorship::cfd::mesh {
namespace {

constexpr std::size_t max_listed = 10;

using FaceKey = std::array<std::int64_t, 3>;

FaceKey sorted_key(std::int64_t a, std::int64_t b, std::int64_t c) {
  FaceKey k{a, b, c};
  std::sort(k.begin(), k.end());
  return k;
}

std::string fmt_point(const Point& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.6g, %.6g, %.6g) m", p[0], p[1], p[2]);
  return buf;
}

Point face_centroid(const TetMesh& m, const std::array<std::int64_t, 3>& f) {
  Point p{0, 0, 0};
  for (auto v : f)
    for (int d = 0; d < 3; ++d) p[d] += m.nodes[static_cast<std::size_t>(v)][d] / 3.0;
  return p;
}

/// "N things: first, second, ... and K more." followed by advice.
class Listing {
 public:
  void add(const std::string& item) {
    if (m_items.size() < max_listed) m_items.push_back(item);
    ++m_count;
  }
  std::size_t count() const { return m_count; }
  std::string text(const std::string& head, const std::string& advice) const {
    std::ostringstream s;
    s << m_count << " " << head << ":";
    for (const auto& i : m_items) s << "\n    " << i;
    if (m_count > m_items.size()) s << "\n    ... and " << (m_count - m_items.size()) << " more";
    s << "\n  " << advice;
    return s.str();
  }

 private:
  std::vector<std::string> m_items;
  std::size_t m_count = 0;
};

// Indices first: nothing else is safe to compute with bad ones. False (and
// the problem recorded) if any is out of range.
bool check_indices(const TetMesh& m, MeshCheck& r) {
  const auto nn = static_cast<std::int64_t>(m.nodes.size());
  const int ng = static_cast<int>(m.group_names.size());
  Listing bad;
  for (std::size_t c = 0; c < m.tets.size(); ++c)
    for (auto v : m.tets[c])
      if (v < 0 || v >= nn) {
        bad.add("cell " + std::to_string(c) + " uses node " + std::to_string(v));
        break;
      }
  if (m.boundary_face_group.size() != m.boundary_faces.size())
    bad.add(std::to_string(m.boundary_faces.size()) + " boundary faces but " +
            std::to_string(m.boundary_face_group.size()) + " group indices");
  for (std::size_t f = 0; f < m.boundary_faces.size(); ++f) {
    for (auto v : m.boundary_faces[f])
      if (v < 0 || v >= nn) {
        bad.add("boundary face " + std::to_string(f) + " uses node " + std::to_string(v));
        break;
      }
    if (f < m.boundary_face_group.size() && (m.boundary_face_group[f] < 0 || m.boundary_face_group[f] >= ng))
      bad.add("boundary face " + std::to_string(f) + " has group index " + std::to_string(m.boundary_face_group[f]));
  }
  r.bad_indices = bad.count();
  if (bad.count()) {
    r.problems.push_back(bad.text("bad node or group indices (nodes: " + std::to_string(nn) + ", groups: " +
                                      std::to_string(ng) + ")",
                                  "The mesh data is corrupt: regenerate or re-read it."));
    return false;
  }
  return true;
}

// Cell volumes against the cell's own scale.
void check_volumes(const TetMesh& m, MeshCheck& r) {
  Listing inverted, flat;
  for (std::size_t c = 0; c < m.tets.size(); ++c) {
    const double v = tet_volume(m, c);
    const double l = tet_max_edge(m, c);
    if (std::abs(v) <= 1e-12 * l * l * l) {
      flat.add("cell " + std::to_string(c) + " at " + fmt_point(tet_centroid(m, c)) + ", volume " + std::to_string(v) + " m^3");
    } else if (v < 0.0) {
      inverted.add("cell " + std::to_string(c) + " at " + fmt_point(tet_centroid(m, c)) + ", volume " + std::to_string(v) + " m^3");
    }
  }
  r.inverted_cells = inverted.count();
  r.zero_volume_cells = flat.count();
  if (inverted.count())
    r.problems.push_back(inverted.text("inverted cells (negative volume)",
                                       "Read meshes through read_gmsh, which orients every cell; a generated mesh with these is a bug."));
  if (flat.count())
    r.problems.push_back(flat.text("zero-volume cells (|V| <= 1e-12 l_max^3)",
                                   "Remesh: these slivers have no interior; check for duplicate or coplanar nodes there."));
}

// Faces of all cells, sorted: count 1 = surface, 2 = interior, > 2 = non-manifold.
void check_faces(const TetMesh& m, MeshCheck& r) {
  std::vector<std::pair<FaceKey, std::size_t>> faces;
  faces.reserve(4 * m.tets.size());
  for (std::size_t c = 0; c < m.tets.size(); ++c) {
    const auto& t = m.tets[c];
    faces.push_back({sorted_key(t[1], t[2], t[3]), c});
    faces.push_back({sorted_key(t[0], t[2], t[3]), c});
    faces.push_back({sorted_key(t[0], t[1], t[3]), c});
    faces.push_back({sorted_key(t[0], t[1], t[2]), c});
  }
  std::sort(faces.begin(), faces.end());

  std::vector<std::pair<FaceKey, std::size_t>> bfaces;  // key, boundary face index
  bfaces.reserve(m.boundary_faces.size());
  for (std::size_t f = 0; f < m.boundary_faces.size(); ++f) {
    const auto& b = m.boundary_faces[f];
    bfaces.push_back({sorted_key(b[0], b[1], b[2]), f});
  }
  std::sort(bfaces.begin(), bfaces.end());
  Listing duplicates;
  for (std::size_t i = 1; i < bfaces.size(); ++i)
    if (bfaces[i].first == bfaces[i - 1].first) {
      const auto a = bfaces[i - 1].second, b = bfaces[i].second;
      duplicates.add("face at " + fmt_point(face_centroid(m, m.boundary_faces[b])) + " in groups '" +
                     m.group_names[static_cast<std::size_t>(m.boundary_face_group[a])] + "' and '" +
                     m.group_names[static_cast<std::size_t>(m.boundary_face_group[b])] + "'");
    }

  Listing nonmanifold, unassigned, not_on_surface;
  std::size_t bi = 0;
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i + 1;
    while (j < faces.size() && faces[j].first == faces[i].first) ++j;
    const std::size_t count = j - i;
    const FaceKey& key = faces[i].first;
    // boundary faces with keys before this one are faces of no cell
    while (bi < bfaces.size() && bfaces[bi].first < key) {
      const auto f = bfaces[bi].second;
      not_on_surface.add("face " + std::to_string(f) + " of group '" +
                         m.group_names[static_cast<std::size_t>(m.boundary_face_group[f])] + "' at " +
                         fmt_point(face_centroid(m, m.boundary_faces[f])) + " is a face of no cell");
      ++bi;
    }
    bool listed = false;
    while (bi < bfaces.size() && bfaces[bi].first == key) {
      listed = true;
      if (count != 1) {
        const auto f = bfaces[bi].second;
        not_on_surface.add("face " + std::to_string(f) + " of group '" +
                           m.group_names[static_cast<std::size_t>(m.boundary_face_group[f])] + "' at " +
                           fmt_point(face_centroid(m, m.boundary_faces[f])) + " lies between " +
                           std::to_string(count) + " cells");
      }
      ++bi;
    }
    const Point centre = face_centroid(m, key);
    if (count > 2) {
      std::string cells;
      for (std::size_t k = i; k < j && k < i + 4; ++k) cells += (k > i ? ", " : "") + std::to_string(faces[k].second);
      nonmanifold.add("face at " + fmt_point(centre) + " shared by " + std::to_string(count) + " cells (" + cells + ")");
    } else if (count == 1 && !listed) {
      unassigned.add("face of cell " + std::to_string(faces[i].second) + " at " + fmt_point(centre));
    }
    i = j;
  }
  for (; bi < bfaces.size(); ++bi) {
    const auto f = bfaces[bi].second;
    not_on_surface.add("face " + std::to_string(f) + " of group '" +
                       m.group_names[static_cast<std::size_t>(m.boundary_face_group[f])] + "' at " +
                       fmt_point(face_centroid(m, m.boundary_faces[f])) + " is a face of no cell");
  }
  r.nonmanifold_faces = nonmanifold.count();
  r.unassigned_surface_faces = unassigned.count();
  r.faces_not_on_surface = not_on_surface.count();
  r.duplicate_boundary_faces = duplicates.count();
  if (nonmanifold.count())
    r.problems.push_back(nonmanifold.text("non-manifold faces (more than two cells)",
                                          "The volume mesh overlaps itself there: remesh (overlapping volumes, or duplicated elements)."));
  if (unassigned.count())
    r.problems.push_back(unassigned.text("boundary faces in no group",
                                         "Put every boundary surface in a named physical group (Gmsh: Physical Surface(\"name\") = {...};)."));
  if (not_on_surface.count())
    r.problems.push_back(not_on_surface.text("boundary-group faces that are not on the boundary",
                                             "Remove interior surfaces from the physical groups, or remesh so that groups and cells conform."));
  if (duplicates.count())
    r.problems.push_back(duplicates.text("boundary faces listed twice",
                                         "Each boundary surface must be in exactly one physical group."));
}

// Names: every group with faces must have a boundary condition, and every
// mapped name must exist.
void check_group_names(const TetMesh& m, std::span<const std::string> mapped, MeshCheck& r) {
  const int ng = static_cast<int>(m.group_names.size());
  std::vector<std::size_t> faces_in(static_cast<std::size_t>(ng), 0);
  for (int g : m.boundary_face_group) ++faces_in[static_cast<std::size_t>(g)];
  std::string mapped_list;
  for (const auto& s : mapped) mapped_list += (mapped_list.empty() ? "" : ", ") + ("'" + s + "'");
  std::string mesh_list;
  for (int g = 0; g < ng; ++g)
    if (faces_in[static_cast<std::size_t>(g)])
      mesh_list += (mesh_list.empty() ? "" : ", ") + ("'" + m.group_names[static_cast<std::size_t>(g)] + "'");
  for (int g = 0; g < ng; ++g) {
    const auto& name = m.group_names[static_cast<std::size_t>(g)];
    if (faces_in[static_cast<std::size_t>(g)] && std::find(mapped.begin(), mapped.end(), name) == mapped.end())
      r.unmapped_groups.push_back(name);
  }
  for (const auto& s : mapped) {
    bool found = false;
    for (int g = 0; g < ng; ++g)
      if (m.group_names[static_cast<std::size_t>(g)] == s && faces_in[static_cast<std::size_t>(g)]) found = true;
    if (!found) r.missing_groups.push_back(s);
  }
  for (const auto& name : r.unmapped_groups)
    r.problems.push_back("mesh group '" + name + "' (" +
                         std::to_string(faces_in[static_cast<std::size_t>(
                             std::find(m.group_names.begin(), m.group_names.end(), name) - m.group_names.begin())]) +
                         " faces) has no boundary condition; the case maps: " +
                         (mapped_list.empty() ? "(nothing)" : mapped_list) +
                         ".\n  Add a boundary condition for it in the case file, or rename the physical group.");
  for (const auto& name : r.missing_groups)
    r.problems.push_back("the case maps a boundary condition to group '" + name +
                         "', which has no faces in the mesh; the mesh has: " +
                         (mesh_list.empty() ? "(no groups)" : mesh_list) + ".\n  Check the spelling, or the mesh's physical groups.");
}

}  // namespace

std::string MeshCheck::report(const std::string& context) const {
  std::ostringstream s;
  s << context << ": the mesh is not usable (" << problems.size() << " kind" << (problems.size() == 1 ? "" : "s")
    << " of problem):";
  for (const auto& p : problems) s << "\n  - " << p;
  return s.str();
}

void MeshCheck::throw_if_failed(const std::string& context) const {
  if (!ok()) throw std::runtime_error(report(context));
}

MeshCheck check_mesh(const TetMesh& m, std::span<const std::string> mapped) {
  MeshCheck r;
  if (!check_indices(m, r)) return r;
  check_volumes(m, r);
  check_faces(m, r);
  check_group_names(m, mapped, r);
  return r;
}

}  // namespace rotorship::cfd::mesh
