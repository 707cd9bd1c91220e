#pragma once
// Checkpoint and restart of the flow: one binary file per rank with the
// clock, the conserved state of its owned cells and their global ids (format
// 2 adds the variable count and a CRC-32 of the cells; format 1 files, without
// them, are still read). The state is all an SSP-RK3 step depends on, so a
// restart continues like the uninterrupted run: bit for bit at the same rank
// count, and on another rank count too as far as the partitioned arithmetic is
// (tests/mpi/cfd: partitioned == serial to the last bit in practice).
//
// Partition on read: a checkpoint written by R ranks restarts on any number.
// When this rank's file holds exactly this rank's cells (same rank count,
// same METIS partition) it is read alone; otherwise every rank reads all R
// files and keeps the cells it owns, looked up by global id (one int32 per
// global cell for the map; each rank reads the whole state once).

#include <filesystem>

#include "cfd/flow/euler_solver.hpp"

namespace rotorship::cfd::io {

inline constexpr int k_checkpoint_format = 2;

/// Collective. Writes dir/rank_<r>.bin (and dir/info.txt on rank 0).
void write_checkpoint(const flow::EulerSolver& solver, const std::filesystem::path& dir);

/// Collective. Throws on every rank naming the file if one is missing,
/// damaged, of another mesh (cell count), or leaves an owned cell without a value.
void read_checkpoint(flow::EulerSolver& solver, const std::filesystem::path& dir);

}  // namespace rotorship::cfd::io
