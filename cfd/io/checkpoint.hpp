#pragma once
// Checkpoint and restart: one binary file per rank with the clock, the
// conserved state of its owned cells and their global ids. A restart at the
// same rank count (same METIS partition) continues bit-for-bit like the
// uninterrupted run: the state is all an SSP-RK3 step depends on.

#include <filesystem>

#include "cfd/flow/euler_solver.hpp"

namespace rotorship::cfd::io {

/// Collective. Writes dir/rank_<r>.bin (and dir/info.txt on rank 0).
void write_checkpoint(const flow::EulerSolver& solver, const std::filesystem::path& dir);

/// Collective. Throws naming the file if it is missing, from another rank
/// count, or its cells differ from this rank's.
void read_checkpoint(flow::EulerSolver& solver, const std::filesystem::path& dir);

}  // namespace rotorship::cfd::io
