#pragma once
// VTK XML snapshots that ParaView opens: one .vtu per rank (its owned cells,
// binary appended data) and a .pvtu written by rank 0 that lists them; cell
// fields density, velocity, pressure, vorticity magnitude (|curl u| from the
// solver's gradients), rank. A .pvd collection indexes the snapshots by time.

#include <filesystem>
#include <string>
#include <vector>

#include "cfd/flow/euler_solver.hpp"

namespace rotorship::cfd::io {

/// Collective. Writes dir/<base>_<step>.pvtu and dir/<base>_<step>/<rank>.vtu;
/// call solver.refresh_derived() first. Returns the .pvtu path (on every rank).
std::filesystem::path write_snapshot(const flow::EulerSolver& solver, const std::filesystem::path& dir,
                                     const std::string& base);

/// Rank 0: (re)writes dir/<base>.pvd listing (time, file) pairs.
void write_collection(const std::filesystem::path& dir, const std::string& base,
                      const std::vector<std::pair<double, std::filesystem::path>>& entries);

}  // namespace rotorship::cfd::io
