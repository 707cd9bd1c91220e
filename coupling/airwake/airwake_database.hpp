#pragma once
// Reads an airwake database (coupling/airwake/FORMAT.md) for the flight
// simulation's one-way coupling: the rotor-free CFD airwake at any point and
// time, trilinear in space and linear in time between the stored frames.
//
//   AirwakeDatabase db = AirwakeDatabase::open("airwake.rsaw");
//   Vec3 u = db.velocity({x, y, z}, t);   // m/s, Earth frame

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "coupling/airwake/lattice.hpp"

namespace rotorship::airwake {

enum class TimeMode {
  bounded,   ///< a time outside [first_time, last_time] is an error
  periodic,  ///< the record repeats: t -> first_time + (t - first_time) mod (last_time - first_time)
};

class AirwakeDatabase {
 public:
  /// Maps the file, checks its header, size and footer, and (verify_crc) its CRC-32.
  /// Throws AirwakeError naming the file and what is wrong.
  static AirwakeDatabase open(const std::filesystem::path& path, TimeMode mode = TimeMode::bounded,
                              bool verify_crc = true);

  /// Air velocity at `point` (m, Earth frame) and `time` (s): trilinear in
  /// space between the 8 surrounding lattice points, linear in time between
  /// the two surrounding frames. A database of one frame is steady (any time).
  /// Throws AirwakeError for a point outside the lattice (a point on its faces
  /// is inside) or, in bounded mode, a time outside the frames.
  Vec3 velocity(const Vec3& point, double time) const;

  /// The stored value at lattice point (i, j, k) of frame f.
  Vec3 sample(std::int64_t frame, std::int64_t i, std::int64_t j, std::int64_t k) const;

  const Lattice& lattice() const;
  std::int64_t frame_count() const;
  double first_time() const;      ///< s
  double frame_interval() const;  ///< s
  double last_time() const;       ///< s, first_time + (frame_count - 1) frame_interval
  const std::filesystem::path& path() const;

 private:
  struct Mapping;
  std::shared_ptr<const Mapping> m_map;
  TimeMode m_mode = TimeMode::bounded;
};

}  // namespace rotorship::airwake
