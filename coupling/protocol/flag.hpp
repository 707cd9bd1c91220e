#pragma once
// The paper's check-parameter files (Alpman et al. 2007, "Fully-Coupled
// Simulation Procedure"): an integer 0, 1 or 2 that a code sets when its output
// file is ready and the other code sets back to 0 after reading it. Here each
// flag also names the run and the step, so a leftover or old file is never
// read as new:
//
//   <check> run=<run id> step=<n>\n        e.g. "1 run=5f0c2a9e41d7b386 step=17"
//
// flightsim.flag guards trim.dat (check 2, step -1) and loads.dat (check 1);
// cfd.flag guards velocities.dat (check 1).

#include <cstdint>
#include <string>
#include <string_view>

#include "coupling/protocol/errors.hpp"

namespace rotorship::protocol {

enum class Check : int {
  wait = 0,   ///< computing; do not read
  ready = 1,  ///< the guarded data file holds step `step`
  trim = 2,   ///< trim.dat is ready (start of the run only)
};

struct Flag {
  Check check = Check::wait;
  std::string run;
  std::int64_t step = 0;
};

/// "<check> run=<id> step=<n>\n".
std::string format_flag(const Flag& flag);

/// Parses a flag file's text; throws ProtocolError naming `file` and quoting
/// the text if it is not exactly "<0|1|2> run=<id> step=<integer>".
Flag parse_flag(std::string_view text, const std::string& file);

/// What a reader waiting for (`run`, `check`, `step`) should do with a flag.
enum class FlagVerdict {
  ready,  ///< the data it waits for is there
  wait,   ///< not yet: check 0, or an older step (stale, never read as new)
};

/// Decides whether `flag` announces the data a reader expects. Throws
/// ProtocolError naming `file` if the flag belongs to another run, announces a
/// later step than expected (the two sides are out of step), or carries a
/// check parameter other than 0 or the expected one (e.g. loads while trim was
/// expected).
FlagVerdict judge_flag(const Flag& flag, const std::string& run, Check expected, std::int64_t step,
                       const std::string& file);

}  // namespace rotorship::protocol
