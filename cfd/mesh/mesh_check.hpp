#pragma once
// Validity checks of a tetrahedral mesh against the boundary conditions a
// case maps to its groups. Collects every problem, then the caller fails once
// (check_mesh(...).throw_if_failed(context)) with a report that lists each
// kind of problem, the first few cells or faces with their index and position,
// and what to do about it.
//
// Checked:
//  - node indices in range; group indices in range;
//  - inverted (negative volume) and zero-volume cells: |V| <= 1e-12 l_max^3;
//  - non-manifold faces (shared by more than two cells);
//  - faces of the tet surface that belong to no boundary group;
//  - boundary-group faces that are not on the surface (interior, or not a
//    face of any cell), and faces listed twice;
//  - group names of the mesh that no boundary condition maps, and mapped
//    names that are absent from the mesh.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "tet_mesh.hpp"

namespace rotorship::cfd::mesh {

struct MeshCheck {
  std::size_t bad_indices = 0;
  std::size_t inverted_cells = 0;
  std::size_t zero_volume_cells = 0;
  std::size_t nonmanifold_faces = 0;
  std::size_t unassigned_surface_faces = 0;
  std::size_t faces_not_on_surface = 0;
  std::size_t duplicate_boundary_faces = 0;
  std::vector<std::string> unmapped_groups;  ///< in the mesh, no boundary condition
  std::vector<std::string> missing_groups;   ///< mapped, but no face in the mesh
  /// One paragraph per kind of problem found, in the order above.
  std::vector<std::string> problems;

  bool ok() const { return problems.empty(); }
  /// All problems, one paragraph each, preceded by `context` (e.g. the file).
  std::string report(const std::string& context) const;
  /// Throws std::runtime_error(report(context)) unless ok().
  void throw_if_failed(const std::string& context) const;
};

/// `groups_with_boundary_conditions`: the group names the case maps to a
/// boundary condition. Checking the mesh alone (no mapping to check): pass
/// mesh.group_names.
MeshCheck check_mesh(const TetMesh& mesh, std::span<const std::string> groups_with_boundary_conditions);

}  // namespace rotorship::cfd::mesh
