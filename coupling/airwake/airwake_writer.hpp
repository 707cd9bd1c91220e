#pragma once
// Writes an airwake database (coupling/airwake/FORMAT.md) frame by frame, as
// the rotor-free CFD run samples it. The file appears under its final name
// only at close(), complete, with its CRC footer (written as a temporary in
// the same directory, then renamed); a writer destroyed without close()
// removes the temporary, so an incomplete database never exists.
//
//   AirwakeWriter w("airwake.rsaw", lattice, 0.1);       // frames 0.1 s apart
//   for (...) w.append_frame(t, velocities);            // lattice order, m/s
//   w.close();

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <span>
#include <string>

#include "coupling/airwake/lattice.hpp"
#include "coupling/protocol/crc32.hpp"

namespace rotorship::airwake {

class AirwakeWriter {
 public:
  /// @pre  lattice has >= 2 points and spacing > 0 along each axis; frame_interval > 0;
  ///       the directory of `path` exists.
  /// @post a temporary file next to `path` is open; nothing is at `path` yet.
  AirwakeWriter(std::filesystem::path path, const Lattice& lattice, double frame_interval);
  ~AirwakeWriter();
  AirwakeWriter(const AirwakeWriter&) = delete;
  AirwakeWriter& operator=(const AirwakeWriter&) = delete;

  /// Appends the velocities (m/s, Earth frame) at every lattice point, in
  /// lattice order (Lattice::index). The first frame's time sets t0; frame k
  /// must have time t0 + k * frame_interval (to 1e-6 of the interval).
  void append_frame(double time, std::span<const Vec3> velocity);

  /// Writes header and footer and renames the file into place.
  /// @pre at least one frame appended. @post `path` holds the database.
  void close();

  std::int64_t frame_count() const { return m_frames; }

 private:
  std::string header() const;

  std::filesystem::path m_path;
  std::filesystem::path m_temp;
  Lattice m_lattice;
  double m_dt;
  double m_t0 = 0.0;
  std::int64_t m_frames = 0;
  std::FILE* m_file = nullptr;
  protocol::Crc32 m_crc;
};

}  // namespace rotorship::airwake
