#pragma once
// A solid read from a geometry file (the case key cfd.geometry.file), cut out
// of the mesh domain: a ship's hull and superstructure as CAD.
//
// Files, all read through Gmsh's OpenCASCADE kernel:
//   .geo         a Gmsh script (SetFactory("OpenCASCADE")): its volumes are the
//                solid, its Physical Surface groups name the surfaces. A .geo
//                may Merge or ShapeFromFile a STEP or BREP and name its faces.
//   .step/.stp   a STEP file (read in metres, whatever unit it declares), and
//   .brep/.brp   a BREP file (no units: metres): every surface in one group,
//                the case key cfd.geometry.group.
// STL is not read: a triangulated surface has no volume for the cut (wrap it
// in a .geo that makes one).
//
// Frames: the file is in the Earth frame (x North, y East, z down) or, as CAD
// usually is, East-North-Up (X East, Y North, Z up), turned into the Earth
// frame by x = Y, y = X, z = -Z (a half turn about (1, 1, 0)/sqrt 2). Then it
// is scaled by `scale` and its origin moved to `offset` (Earth frame, m).
//
// Every surface of the cut that comes from the geometry is named by the group
// of the geometry's surface it lies on (geometry_surfaces: the geometry meshed
// on its own, and a point of the cut surface's largest triangle matched to the
// nearest triangle of that mesh), so the names survive the boolean cut, which
// renumbers the surfaces.

#include <array>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "tet_mesh.hpp"

namespace rotorship::cfd::mesh {

enum class GeometryFrame { earth, east_north_up };

struct GeometrySpec {
  std::filesystem::path file;  ///< as given to Gmsh (mesh_spec_from_case resolves it against the case file)
  /// geometry_content_hash(file): the mesh cache keys on it, not on the path.
  std::string content_hash;
  std::string group;  ///< STEP/BREP: the group of all its surfaces (a .geo names its own)
  GeometryFrame frame = GeometryFrame::earth;
  double scale = 1.0;              ///< file units -> m (after the frame turn)
  Point offset{0.0, 0.0, 0.0};     ///< m, Earth frame: where the file's origin lies
};

/// A geometry file's problem: the message names the file.
class GeometryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class GeometryKind { geo, occ_shape };

/// From the extension (case-insensitive); throws GeometryError for others
/// (naming the file and the kinds that are read).
GeometryKind geometry_kind(const std::filesystem::path& file);

/// SHA-256 (hex) over the file's bytes and, for a .geo, those of every file it
/// names in Merge, ShapeFromFile or Include (relative to the .geo's folder):
/// sha256 of the lines "<name> <sha256 of its bytes>". Throws GeometryError
/// naming the .geo and line when a named file does not exist.
std::string geometry_content_hash(const std::filesystem::path& file);

/// The names of the domain's sides, which no geometry group may take.
const std::vector<std::string>& domain_side_names();

/// One named surface of the geometry, as the stand-alone geometry meshes it.
struct GeometrySurface {
  std::string group;                         ///< "" when in no physical group
  int tag = 0;                               ///< its surface tag in the geometry file
  std::vector<std::array<Point, 3>> triangles;
};

/// What a geometry file holds, in the Earth frame after frame, scale, offset.
struct GeometryInfo {
  std::vector<std::string> groups;  ///< physical surface group names, in the file's order
  int volumes = 0;
  Point lower{0, 0, 0}, upper{0, 0, 0};  ///< bounding box, m
  double solid_volume = 0.0;             ///< m^3
};

/// Loads the geometry into Gmsh's current model (Gmsh open), turned, scaled
/// and moved, with its physical groups removed (the cut renumbers the
/// surfaces) and synchronised; returns its volumes. Throws GeometryError:
/// no volume, a volume that does not close, a .geo that meshes, a group name
/// that is a domain side's, a STEP/BREP without `group`.
/// `info` and `surfaces` (the group and tag of each surface, no triangles)
/// are filled if given.
std::vector<std::pair<int, int>> load_geometry(const GeometrySpec& spec, GeometryInfo* info = nullptr,
                                               std::vector<GeometrySurface>* surfaces = nullptr);

/// The geometry meshed on its own (surfaces only) with the size field `size`,
/// in a model of its own that is removed after; Gmsh open, the current model
/// is `current` again on return.
std::vector<GeometrySurface> mesh_geometry_surfaces(const GeometrySpec& spec,
                                                    const std::function<double(double, double, double)>& size,
                                                    const std::string& current);

/// Opens Gmsh, loads the geometry into a model of its own, closes Gmsh: for
/// the checks before meshing (not while other code holds Gmsh open).
GeometryInfo inspect_geometry(const GeometrySpec& spec);

/// Throws GeometryError naming the file unless the geometry's bounding box
/// lies inside the domain's sides and below its top and reaches above the
/// ground (z < 0); below the ground (z > 0, a ship's draft) is cut away.
void check_geometry_in_domain(const GeometrySpec& spec, const GeometryInfo& info, double x_min, double x_max,
                              double y_min, double y_max, double height);

/// Distance from p to the triangle (a, b, c) (Ericson, Real-Time Collision
/// Detection, 5.1.5: the closest point by Voronoi regions).
double point_triangle_distance(const Point& p, const Point& a, const Point& b, const Point& c);

/// The group of the geometry surface nearest to p, and that distance.
std::pair<std::string, double> nearest_geometry_group(const std::vector<GeometrySurface>& surfaces, const Point& p,
                                                      int* tag = nullptr);

}  // namespace rotorship::cfd::mesh
