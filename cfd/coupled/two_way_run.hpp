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
// Every `checkpoint_interval` coupling steps (and at step 0, after the trim
// flow) the time loop writes a step checkpoint (cfd/io/step_checkpoint.hpp);
// a run resumed from one (`restart_step` >= 0) skips the trim flow and
// continues the coupled clock where it was.
// A stop signal (protocol::stop_requested on any rank, checked collectively
// after every sub-step and between steps) or the peer gone ends the run with
// time::StopRun; stop_checkpoint() then puts back the flow of the last coupling
// step (kept at each step's start), the step the flight simulation stops at
// too, so the two stop checkpoints resume together.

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
  std::int64_t checkpoint_interval = 0;  ///< coupling steps between step checkpoints (0: none)
  std::string case_hash;                 ///< named in the checkpoints
  std::int64_t restart_step = -1;        ///< >= 0: resumed at this coupling step
  double restart_t0 = 0.0;               ///< s, the resumed run's coupled clock origin (its checkpoint's)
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
  std::optional<io::StepCheckpointInfo> checkpoint_due() override;
  std::optional<io::StepCheckpointInfo> stop_checkpoint() override;

  const TwoWayStats& stats() const { return m_stats; }

 private:
  enum class Phase { start, trim, coupled };
  void trim_progress(const flow::StepInfo& info) const;
  void coupled_progress(const flow::StepInfo& info) const;
  /// Collective: StopRun if any rank was asked to stop.
  void check_stop_request() const;
  /// Runs an exchange call; its error (thrown on every rank) becomes StopRun.
  template <class F>
  auto exchange(F&& call, const std::string& what);
  io::StepCheckpointInfo stamp(std::int64_t step) const;

  flow::EulerSolver& m_solver;
  const sample::PointSampler& m_sampler;
  CfdExchange& m_exchange;
  TwoWaySettings m_settings;
  TwoWayStats m_stats;
  Phase m_phase = Phase::start;
  std::int64_t m_step = -1;     ///< the coupling step under way (the last one done between segments)
  std::int64_t m_checkpoint_step = -1;  ///< the step whose checkpoint is due now (-1: none)
  bool m_at_step_boundary = false;      ///< the flow is that of step m_step + 1's start
  std::vector<flow::Cons> m_step_start;  ///< the flow at step m_step's start
  double m_step_start_time = 0.0;
  std::int64_t m_step_start_count = 0;
  double m_t0 = 0.0;            ///< CFD time of flight-simulation time 0 (after the trim flow)
  double m_trim_begin = 0.0;    ///< s, CFD time the trim flow started
  double m_loads_time = 0.0;    ///< s, flight-simulation time of the current loads
  std::vector<protocol::Vec3> m_sample_points;
  std::chrono::steady_clock::time_point m_wall0, m_trim_wall0, m_coupled_wall0;
};

}  // namespace rotorship::cfd::coupled
