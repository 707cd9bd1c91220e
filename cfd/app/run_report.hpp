#pragma once
// The run's end-of-run report of where its wall time went and what set its
// time step, printed by rank 0 in lines that rotorship-bench-coupled
// (bench/coupled) parses:
//   profile: phase="coupled" name="cfd step" rank0_s=12.3 max_s=12.4 calls=1500
//     one line per entry of the solver's WallProfile (cfd/time/wall_profile.hpp):
//     rank 0's seconds and the largest over ranks (phase "run": a run of one phase)
//   stable-step: ...
//     the per-cell CFL-1 steps dt_c of the last step (EulerSolver::cell_stable_steps):
//     the smallest (it sets the global step, times the CFL number) and where,
//     how many cells lie within 1 %, 10 %, 50 % of it, a histogram of
//     dt_c / min in octaves, and the work a local time stepping would need
//     against the global step (ideal: each cell its own dt_c; by levels:
//     dt_min 2^floor(log2(dt_c / dt_min))).
// Collective.

#include "cfd/flow/euler_solver.hpp"

namespace rotorship::cfd::app {

void print_run_report(const flow::EulerSolver& solver);

}  // namespace rotorship::cfd::app
