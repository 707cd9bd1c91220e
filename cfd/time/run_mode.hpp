#pragma once
// What drives rotorship-cfd's one time loop (cfd/app/time_loop.hpp): the run
// is a sequence of segments of simulated time, each advanced in as many
// solver steps as stability needs; the mode says what the segments are and
// what happens at their ends.
//   standalone  one segment to cfd.end_time, outputs after every step
//   two-way     the trim flow, then one segment per coupling step: receive
//               the loads at its start, send the velocities at its end
//               (cfd/coupled/two_way_run.hpp)

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "cfd/flow/euler_solver.hpp"
#include "cfd/io/step_checkpoint.hpp"

namespace rotorship::cfd::time {

/// When the loop runs the outputs scheduler within a segment.
enum class SegmentOutputs { after_each_step, at_end, none };

/// One stretch of simulated time.
struct Segment {
  double target = 0.0;         ///< s: each step is cut to land on it
  double stop_before = 0.0;    ///< s: the loop steps while time < stop_before (target less round-off)
  std::int64_t max_steps = -1; ///< at most this many steps (-1: no limit)
  SegmentOutputs outputs = SegmentOutputs::at_end;
};

/// Thrown by a mode on every rank at once (after a collective decision: a
/// stop signal, the peer gone) to end the run where it stands.
class StopRun : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class RunMode {
 public:
  virtual ~RunMode() = default;
  /// Starts the next segment (two-way: receives and applies the loads);
  /// false: the run is complete. Collective.
  virtual bool begin_segment(Segment& next) = 0;
  /// After each step (progress lines).
  virtual void after_step(const flow::StepInfo& info) = 0;
  /// At the segment's end, before its outputs (two-way: samples and sends the
  /// velocities). Collective.
  virtual void end_segment(const flow::StepInfo& last) = 0;
  /// After a segment's outputs: the step checkpoint due now (run, case hash,
  /// step, coupled clock; two-way: every coupling.checkpoint_interval steps), or none.
  virtual std::optional<io::StepCheckpointInfo> checkpoint_due() { return std::nullopt; }
  /// After a StopRun: puts the solver back at the last coupling step it can
  /// resume from and names it (two-way), or none. Collective.
  virtual std::optional<io::StepCheckpointInfo> stop_checkpoint() { return std::nullopt; }
  /// After the final outputs of a completed run: summary line, the peer told.
  virtual void finish() = 0;
  /// The run stopped on `error` (a failure checkpoint is kept): tell whoever
  /// waits for this run why (two-way: the exit file).
  virtual void fail(const std::string& error) = 0;
};

}  // namespace rotorship::cfd::time
