#pragma once
// The regular lattice an airwake database is sampled on: Earth frame (x North,
// y East, z down), SI. Point (i, j, k) lies at origin + (i dx, j dy, k dz);
// points are numbered x fastest, then y, then z:
//   p = i + nx (j + ny k),   0 <= i < nx, 0 <= j < ny, 0 <= k < nz.

#include <array>
#include <cstdint>

namespace rotorship::airwake {

using Vec3 = std::array<double, 3>;

struct Lattice {
  Vec3 origin{};                        ///< m, the point (0, 0, 0)
  Vec3 spacing{};                       ///< m, > 0 along each axis
  std::array<std::int64_t, 3> count{};  ///< points along x, y, z; >= 2 each

  std::int64_t point_count() const { return count[0] * count[1] * count[2]; }
  std::int64_t index(std::int64_t i, std::int64_t j, std::int64_t k) const { return i + count[0] * (j + count[1] * k); }
  Vec3 point(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return {origin[0] + static_cast<double>(i) * spacing[0], origin[1] + static_cast<double>(j) * spacing[1],
            origin[2] + static_cast<double>(k) * spacing[2]};
  }
  /// The far corner, origin + (n - 1) spacing.
  Vec3 upper() const { return point(count[0] - 1, count[1] - 1, count[2] - 1); }
};

}  // namespace rotorship::airwake
