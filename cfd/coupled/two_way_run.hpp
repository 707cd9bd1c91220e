#pragma once
// The CFD's half of the fully-coupled run (Alpman et al. 2007, "Fully-Coupled
// Simulation Procedure"; DESIGN.md "Time stepping and the exchange"), as a
// mode of rotorship-cfd's time loop (cfd/time/run_mode.hpp):
//   1. receive the trim loads (flag 2) and converge a trim flow with them for
//      `trim_time` (one-way: nothing goes back);
//   2. for each coupling step n: receive loads.dat(n), hand each rotor state to
//      the source of the same name (blade segments swept round at the rotor
//      speed during the sub-steps), advance the flow by exactly one coupling
//      step in as many sub-steps as the solver's stability needs, sample the
//      velocity at the requested points, send velocities.dat(n).
// The flight simulation uses those velocities in step n+1 (the paper's
// one-step lag). finish() writes exit.cfd with status ok, fail() with status
// error and the reason, so the flight simulation stops naming it.

#include <chrono>
#include <cstdint>
#include <string>

#include "cfd/coupled/cfd_exchange.hpp"
#include "cfd/flow/euler_solver.hpp"
#include "cfd/sample/point_sampler.hpp"
#include "cfd/time/run_mode.hpp"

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

/// The solver's sources must include one rotor source per rotor the flight
/// simulation sends (by name). A protocol or peer error throws on every rank
/// from the collective calls; the caller reports it.
class TwoWayRun final : public time::RunMode {
 public:
  TwoWayRun(flow::EulerSolver& solver, const sample::PointSampler& sampler, CfdExchange& exchange,
            const TwoWaySettings& settings);
  bool begin_segment(time::Segment& next) override;
  void after_step(const flow::StepInfo& info) override;
  void end_segment(const flow::StepInfo& last) override;
  /// The summary line; exit.cfd status ok.
  void finish() override;
  /// exit.cfd status error with `error` as the reason.
  void fail(const std::string& error) override;

  const TwoWayStats& stats() const { return m_stats; }

 private:
  enum class Phase { start, trim, coupled };
  void trim_progress(const flow::StepInfo& info) const;
  void coupled_progress(const flow::StepInfo& info) const;

  flow::EulerSolver& m_solver;
  const sample::PointSampler& m_sampler;
  CfdExchange& m_exchange;
  TwoWaySettings m_settings;
  TwoWayStats m_stats;
  Phase m_phase = Phase::start;
  std::int64_t m_step = -1;     ///< the coupling step under way
  double m_t0 = 0.0;            ///< CFD time of flight-simulation time 0 (after the trim flow)
  double m_trim_begin = 0.0;    ///< s, CFD time the trim flow started
  double m_loads_time = 0.0;    ///< s, flight-simulation time of the current loads
  std::vector<protocol::Vec3> m_sample_points;
  std::chrono::steady_clock::time_point m_wall0, m_trim_wall0, m_coupled_wall0;
};

}  // namespace rotorship::cfd::coupled
