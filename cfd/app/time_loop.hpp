#pragma once
// rotorship-cfd's one time loop, for every mode (cfd/time/run_mode.hpp):
//   outputs due at the start
//   for each segment the mode begins:
//     step to its end (each step cut to land on the segment's end and on the
//     next airwake frame), the mode's after_step, outputs if per step
//     the mode's end_segment, outputs if per segment, the step checkpoint
//     if the mode says one is due (two-way: cfd/io/step_checkpoint.hpp)
//   final outputs (checkpoint, snapshots, ...), the mode's finish
// and one failure path: a step that leaves a non-positive density or
// pressure (flow::PositivityError, which names the rank, cell, position and
// state) is undone, the state of its start written to
// <out>/checkpoint_failure, the error printed by rank 0 and handed to the
// mode's fail() (two-way: the exit file tells the flight simulation why).
// A time::StopRun from the mode (a stop signal, the peer gone: decided on
// every rank at once) ends the run with the mode's stop checkpoint, if it has
// one (two-way: the last coupling step, resumable), and the reason to fail().

#include "cfd/app/output_scheduler.hpp"
#include "cfd/flow/euler_solver.hpp"
#include "cfd/time/run_mode.hpp"

namespace rotorship::cfd::app {

enum class RunResult { completed, positivity_failure, stopped };

/// Collective. Exceptions other than a positivity failure (a peer that is
/// gone, a probe outside the mesh) propagate to the caller.
RunResult run_time_loop(flow::EulerSolver& solver, time::RunMode& mode, OutputScheduler& outputs);
/// The loop itself, without the StopRun path.
RunResult run_segments(flow::EulerSolver& solver, time::RunMode& mode, OutputScheduler& outputs);

}  // namespace rotorship::cfd::app
