#pragma once
// The case-file keys of the CFD's mesh, and the generation spec read from them.
//
//   cfd.mesh.file            text, optional: a Gmsh file to read instead of
//                            generating (relative to the case file)
//   cfd.mesh.cell_size       length: far-field target edge (required to generate)
//   cfd.mesh.size_gradient   growth of the size away from a refinement box (default 0.2)
//   cfd.mesh.target_cells    integer, optional: scale all sizes to about this many cells
//   cfd.mesh.algorithm       hxt | delaunay (default hxt)
//   cfd.mesh.refinement[]    center [vector3 length], half_size [vector3 length], cell_size [length]
//   cfd.domain.x, .y         [min, max] lengths (x North, y East); cfd.domain.height (top at z = -height)
//   cfd.boxes[]              group [text], x [min, max], y [min, max], height [length]
//   cfd.geometry.file        a .geo, STEP or BREP solid cut out of the domain (geometry_file.hpp),
//                            relative to the case file; .group (STEP/BREP), .frame (earth |
//                            east-north-up), .scale, .offset [vector3 length]

#include "coupling/case/case_file.hpp"
#include "coupling/case/case_schema.hpp"
#include "mesh_generator.hpp"

namespace rotorship::cfd::mesh {

void declare_cfd_mesh_keys(casefile::Schema& schema);

/// True when the case names a mesh file (cfd.mesh.file) rather than generating.
bool case_reads_mesh_file(const casefile::CaseFile& c);

/// The generation spec of a case (threads = 1; the caller may change it).
/// Throws casefile::CaseError naming the file, line and key when a key needed
/// for generation is missing or inconsistent ([min, max] not two increasing
/// values, a box outside the domain, ...).
MeshGenSpec mesh_spec_from_case(const casefile::CaseFile& c);

/// The case's geometry file against the domain and the boundary list: opens
/// it (Gmsh: not while other code holds Gmsh open) and throws
/// casefile::CaseError when a group of `mapped` (the cfd.boundaries groups)
/// is no side, box or geometry group (naming the file, the group and the
/// groups there are), or GeometryError when the geometry does not close or
/// leaves the domain. Does nothing for a case without cfd.geometry.
void check_case_geometry(const casefile::CaseFile& c, const MeshGenSpec& spec, const std::vector<std::string>& mapped);

}  // namespace rotorship::cfd::mesh
