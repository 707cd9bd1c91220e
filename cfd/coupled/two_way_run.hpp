#pragma once
// The CFD's half of the fully-coupled run (Alpman et al. 2007, "Fully-Coupled
// Simulation Procedure"; DESIGN.md "Time stepping and the exchange"):
//   1. receive the trim loads (flag 2) and converge a trim flow with them for
//      `trim_time` (one-way: nothing goes back);
//   2. for each coupling step n: receive loads.dat(n), hand each rotor state to
//      the source of the same name (blade segments swept round at the rotor
//      speed during the sub-steps), advance the flow by exactly one coupling
//      step in as many sub-steps as the solver's stability needs, sample the
//      velocity at the requested points, send velocities.dat(n).
// The flight simulation uses those velocities in step n+1 (the paper's
// one-step lag).

#include <cstdint>
#include <functional>
#include <string>

#include "cfd/coupled/cfd_exchange.hpp"
#include "cfd/flow/euler_solver.hpp"
#include "cfd/sample/point_sampler.hpp"

namespace rotorship::cfd::coupled {

struct TwoWaySettings {
  double coupling_step = 0.01;  ///< s, the flight simulation's step
  std::int64_t steps = 0;       ///< coupling steps after trim: round(coupling.duration / coupling.step)
  double trim_time = 0.0;       ///< s of CFD time with the trim loads before step 0
  int progress_every = 10;      ///< coupling steps between progress lines (rank 0)
};

struct TwoWayStats {
  std::int64_t coupling_steps = 0;
  std::int64_t trim_substeps = 0;
  std::int64_t substeps = 0;
  double wall_seconds = 0.0;
};

/// Called after every coupling step (outputs: probes, snapshots, checkpoints).
using AfterStep = std::function<void(std::int64_t step)>;

/// Runs the exchange to the end. Collective. The solver's sources must include
/// one CoupledRotorSource per rotor the flight simulation sends (by name).
/// Throws (on every rank) on a protocol or peer error; the caller reports it.
TwoWayStats run_two_way(flow::EulerSolver& solver, const sample::PointSampler& sampler, CfdExchange& exchange,
                        const TwoWaySettings& settings, const AfterStep& after_step = {});

}  // namespace rotorship::cfd::coupled
