#pragma once
// The CFD's checkpoint of a two-way run at a coupling step: the flow after
// `step` coupling steps (the velocities of step-1 sent), in the directory
//   <out>/checkpoints/step_<step, 9 digits>/
//     rank_<r>.bin, info.txt   the flow (checkpoint.hpp: any rank count reads it)
//     probes.csv               probes.csv as it was then (a resumed run starts from it)
//     checkpoint.txt           what it is (below), written last
// built as step_<n>.partial/ and renamed into place by rank 0 once every rank
// has written: a step directory is complete or absent. The flight
// simulation's checkpoint of the same step (flightsim/io/sim_checkpoint.hpp)
// is taken at the top of its step `step`; a run resumes from a step both
// sides have (tools/rotorship run CASE --restart RUN_DIR).
//
//   rotorship-cfd-checkpoint
//   format_version=2   run=<id>  case_hash=<hash>  step=<n>  reason=<why>
//   coupled_t0=<CFD time of flight-simulation time 0, s>
//   time=<s>  solver_step=<n>  ranks=<R>  cells=<N>
//   next_snapshot=, next_slice=, next_probe=, next_checkpoint= (s: the outputs schedule)
//   snapshots=<count>, snapshot_<i>=<time s> <file>  (the flow.pvd collection so far)
// Reals with 17 significant digits: they read back bit for bit.

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "cfd/flow/euler_solver.hpp"

namespace rotorship::cfd::io {

/// What a step checkpoint names, besides the flow.
struct StepCheckpointInfo {
  std::string run, case_hash;
  std::int64_t step = 0;    ///< the coupling step the run resumes at
  double coupled_t0 = 0.0;  ///< s, CFD time of flight-simulation time 0 (the end of the trim flow)
  std::string reason = "interval";
  // Filled by the writer from the solver / read back:
  double time = 0.0;
  std::int64_t solver_step = 0, ranks = 0, cells = 0;
  // The outputs scheduler's state (OutputScheduler::schedule()).
  double next_snapshot = 0, next_slice = 0, next_probe = 0, next_checkpoint = 0;
  std::vector<std::pair<double, std::filesystem::path>> snapshots;
};

/// <root>/step_000000123
std::filesystem::path step_checkpoint_dir(const std::filesystem::path& root, std::int64_t step);

/// Collective. Writes the step checkpoint under `root` (see above; `probes`:
/// the probes.csv to copy, if it exists) and, rank 0, removes the step
/// directories under `root` older than the `keep` newest up to this one.
/// Returns its directory.
std::filesystem::path write_step_checkpoint(const flow::EulerSolver& solver, const std::filesystem::path& root,
                                            StepCheckpointInfo info, const std::filesystem::path& probes,
                                            int keep = 2);

/// Reads dir/checkpoint.txt; throws std::runtime_error naming the file if it
/// is missing (an incomplete or standalone checkpoint) or malformed.
StepCheckpointInfo read_step_checkpoint_info(const std::filesystem::path& dir);

/// Rank 0 before a resumed run opens its probes: dir/probes.csv (if the
/// checkpoint has one) replaces `probes` atomically, so the rows after the
/// checkpoint's step are gone and the run appends from there.
void restore_probes(const std::filesystem::path& dir, const std::filesystem::path& probes);

}  // namespace rotorship::cfd::io
