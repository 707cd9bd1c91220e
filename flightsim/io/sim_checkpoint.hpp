#pragma once
// The flight simulation's checkpoint of a two-way run: everything the next
// coupling step needs, taken at the top of the time loop of step `step`
// (before the pilot acts and before loads.dat(step) is sent):
//   * the model's state vector (body, blades, azimuth, inflow states: however
//     many the aircraft model has) and the clock;
//   * the pilot's integrator states (PilotModel::integrators);
//   * the CFD's velocities of step-1, which step `step` flies through (the
//     paper's one-step lag; none at step 0);
//   * history.csv so far (header and the rows of every earlier output time):
//     history.csv is written whole at the end, so a resumed run starts from
//     this text and appends, with no gap and no repeated row.
// The CFD's checkpoint of the same step holds the flow after `step` coupling
// steps (cfd/coupled/coupled_checkpoint.hpp); a run resumes from a step both
// sides have (tools/rotorship run CASE --restart RUN_DIR).
//
// File <dir>/step_<step, 9 digits>.ckpt, written atomically (temporary and
// rename, coupling/protocol/atomic_file.hpp): complete or absent. Text, so it
// can be read; reals in C99 hexadecimal (%a), so they read back bit for bit:
//   rotorship-flightsim-checkpoint
//   format_version=1
//   run=<run id>  step=<n>  case_hash=<hash>  time=<s>  reason=<why written>
//   state=<count> <values...>      pilot=<count> <values...>
//   velocities=<count> <x y z ...>
//   history_bytes=<n>
//   <n bytes of history.csv>
//   crc32=<8 hex digits of every byte before this line>

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "flightsim/math/vec.hpp"

namespace rotorship::flightsim {

inline constexpr int k_sim_checkpoint_version = 1;

struct SimCheckpoint {
  std::string run;        ///< the run that wrote it (exchange session)
  std::string case_hash;  ///< protocol::case_file_hash of the case file
  std::int64_t step = 0;  ///< the coupling step it resumes at
  double time = 0.0;      ///< s, flight-simulation time of that step
  std::string reason;     ///< "interval", or what stopped the run
  std::vector<double> state;
  std::vector<double> pilot;
  std::vector<Vec3> velocities;  ///< the CFD's answer to step-1 (empty at step 0)
  std::string history;           ///< history.csv up to (not including) `time`
};

std::string format_sim_checkpoint(const SimCheckpoint& c);
/// Throws std::runtime_error naming `file` and what is wrong (not a
/// checkpoint, another format version, a damaged or truncated file).
SimCheckpoint parse_sim_checkpoint(std::string_view text, const std::string& file);

/// <dir>/step_000000123.ckpt
std::filesystem::path sim_checkpoint_path(const std::filesystem::path& dir, std::int64_t step);
/// Writes it atomically into `dir` (made 0750 if missing), then removes this
/// directory's checkpoints older than the `keep` newest (the peer's latest
/// may lag one interval behind, so keep >= 2).
void write_sim_checkpoint(const std::filesystem::path& dir, const SimCheckpoint& c, int keep = 2);
SimCheckpoint read_sim_checkpoint(const std::filesystem::path& file);

}  // namespace rotorship::flightsim
