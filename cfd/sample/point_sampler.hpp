#pragma once
// Flow state at arbitrary Earth-frame points, wherever they fall among the
// ranks (the coupling's velocities at blade elements and body points, probes,
// slices, the airwake lattice). Each rank locates the points in its owned
// cells (a uniform bucket grid over cell bounding boxes, then barycentric
// coordinates), evaluates W_c + grad W_c . (x - x_c) with the solver's
// gradients, and the answers are gathered in the caller's order. A point on a
// face shared by cells takes the cell of lowest global id, so the answer does
// not depend on the partition.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "cfd/flow/euler_solver.hpp"

namespace rotorship::cfd::sample {

using flow::Prim;
using flow::Vec3;

class PointSampler {
 public:
  enum class Outside { error, nan };  ///< a point in no cell: throw naming it, or NaN values

  explicit PointSampler(const flow::FvMesh& mesh);

  /// Global id of the owned cell containing x, or -1.
  std::int64_t locate(const Vec3& x, std::int32_t* local = nullptr) const;

  /// Primitive state (rho, u, v, w, p) at each point. Collective: every rank
  /// passes the same points; call solver.refresh_derived() first.
  std::vector<Prim> sample(const flow::EulerSolver& solver, std::span<const Vec3> points, Outside outside,
                           const std::string& what = "sample point") const;
  /// Velocity only (m/s).
  std::vector<Vec3> velocity(const flow::EulerSolver& solver, std::span<const Vec3> points, Outside outside,
                             const std::string& what = "sample point") const;

 private:
  const flow::FvMesh& m_mesh;
  Vec3 m_lo{}, m_hi{};
  int m_n[3] = {1, 1, 1};
  double m_inv_h[3] = {1, 1, 1};
  std::vector<std::int32_t> m_start;  ///< CSR over buckets
  std::vector<std::int32_t> m_cells;
  bool contains(std::int32_t c, const Vec3& x) const;
};

}  // namespace rotorship::cfd::sample
