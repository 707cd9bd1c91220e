#include "cfd/coupled/two_way_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cfd/source/rotor_sources.hpp"
#include "cfd/time/hms.hpp"

namespace rotorship::cfd::coupled {

namespace {

// Steps land on `target` (a sum of many sub-steps) to a relative round-off.
time::Segment segment_to(double target, time::SegmentOutputs outputs) {
  time::Segment s;
  s.target = target;
  s.stop_before = target - 1e-12 * std::max(1.0, std::abs(target));
  s.outputs = outputs;
  return s;
}

}  // namespace

TwoWayRun::TwoWayRun(flow::EulerSolver& solver, const sample::PointSampler& sampler, CfdExchange& exchange,
                     const TwoWaySettings& settings)
    : m_solver(solver), m_sampler(sampler), m_exchange(exchange), m_settings(settings) {}

bool TwoWayRun::begin_segment(time::Segment& next) {
  const bool root = m_solver.comm().is_root();
  if (m_phase == Phase::start) {
    // 1. Trim: the flight simulation's trim loads, held (swept) for trim_time.
    m_wall0 = std::chrono::steady_clock::now();
    const protocol::LoadsMessage trim =
        m_solver.profile().time("exchange: cfd waits for loads", [&] { return m_exchange.receive_trim(); });
    source::apply_rotor_states(m_solver.sources(), trim.rotors, m_solver.time());
    if (root)
      std::printf("two-way: trim loads received (%zu rotors); trim flow for %.3f s\n", trim.rotors.size(),
                  m_settings.trim_time);
    m_phase = Phase::trim;
    m_solver.profile().set_phase("trim");
    m_trim_begin = m_solver.time();
    m_trim_wall0 = std::chrono::steady_clock::now();
    // The trim flow runs without outputs: they follow the coupled steps.
    next = segment_to(m_solver.time() + m_settings.trim_time, time::SegmentOutputs::none);
    return true;
  }
  // 2. The coupled steps, each one segment.
  if (m_step + 1 >= m_settings.steps) return false;
  ++m_step;
  const protocol::LoadsMessage loads =
      m_solver.profile().time("exchange: cfd waits for loads", [&] { return m_exchange.receive_loads(m_step); });
  const double t_start = m_t0 + loads.time;
  source::apply_rotor_states(m_solver.sources(), loads.rotors, t_start);
  m_loads_time = loads.time;
  m_sample_points = loads.sample_points;
  next = segment_to(t_start + m_settings.coupling_step, time::SegmentOutputs::at_end);
  return true;
}

void TwoWayRun::after_step(const flow::StepInfo& info) {
  if (m_phase == Phase::trim) {
    ++m_stats.trim_substeps;
    trim_progress(info);
  } else {
    ++m_stats.substeps;
  }
}

// The trim flow can be thousands of sub-steps: its progress too.
void TwoWayRun::trim_progress(const flow::StepInfo& info) const {
  if (!m_solver.comm().is_root() || m_stats.trim_substeps % (10 * m_settings.progress_every) != 0) return;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_trim_wall0).count();
  const double done = (m_solver.time() - m_trim_begin) / std::max(m_settings.trim_time, 1e-300);
  std::printf("trim flow: t %.3f of %.3f s  sub-step %lld  dt %.3e s  CFL %.3f  res %.3e  %.2f sub-steps/s  ETA %s\n",
              m_solver.time() - m_trim_begin, m_settings.trim_time, static_cast<long long>(m_stats.trim_substeps),
              info.dt, info.cfl, info.residual, static_cast<double>(m_stats.trim_substeps) / std::max(wall, 1e-9),
              time::hms(wall * (1.0 - done) / std::max(done, 1e-9)).c_str());
  std::fflush(stdout);
}

void TwoWayRun::end_segment(const flow::StepInfo& last) {
  if (m_phase == Phase::trim) {
    // The coupled clock: flight-sim time t corresponds to CFD time t0 + t.
    m_t0 = m_solver.time();
    m_phase = Phase::coupled;
    m_coupled_wall0 = std::chrono::steady_clock::now();
    m_solver.profile().add("wall", std::chrono::duration<double>(m_coupled_wall0 - m_trim_wall0).count());
    m_solver.profile().set_phase("coupled");
    return;
  }
  protocol::VelocitiesMessage v;
  v.step = m_step;
  v.time = m_loads_time + m_settings.coupling_step;
  m_solver.profile().time("sampling for the flight sim", [&] {
    m_solver.refresh_derived();
    v.velocity = m_sampler.velocity(m_solver, m_sample_points, sample::PointSampler::Outside::error,
                                    "velocity point requested by the flight simulation at step " + std::to_string(m_step));
  });
  m_solver.profile().time("exchange: cfd sends velocities", [&] { m_exchange.send_velocities(v); });
  ++m_stats.coupling_steps;
  coupled_progress(last);
}

void TwoWayRun::coupled_progress(const flow::StepInfo& info) const {
  const std::int64_t n = m_step;
  if (!m_solver.comm().is_root() || !((n + 1) % m_settings.progress_every == 0 || n + 1 == m_settings.steps)) return;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_wall0).count();
  const double rate = static_cast<double>(n + 1) / std::max(wall, 1e-9);
  std::printf("coupled step %lld/%lld  t %.3f s  sub-steps %lld  dt %.3e s  CFL %.3f  res %.3e  %.2f steps/s  ETA %s\n",
              static_cast<long long>(n + 1), static_cast<long long>(m_settings.steps),
              m_loads_time + m_settings.coupling_step, static_cast<long long>(m_stats.substeps), info.dt, info.cfl,
              info.residual, rate, time::hms(static_cast<double>(m_settings.steps - n - 1) / rate).c_str());
  for (const auto& s : m_solver.sources())
    if (const auto* l = source::rotor_loads(*s)) std::printf("  %s\n", source::format_loads(s->name(), *l).c_str());
  std::fflush(stdout);
}

void TwoWayRun::finish() {
  const auto now = std::chrono::steady_clock::now();
  m_stats.wall_seconds = std::chrono::duration<double>(now - m_wall0).count();
  m_solver.profile().add("wall", std::chrono::duration<double>(now - m_coupled_wall0).count());
  m_exchange.finish(protocol::ExitStatus::ok, "completed " + std::to_string(m_stats.coupling_steps) + " coupling steps");
  if (m_solver.comm().is_root())
    std::printf("done: %lld coupling steps, %lld trim + %lld coupled sub-steps, %.1f s wall\n",
                static_cast<long long>(m_stats.coupling_steps), static_cast<long long>(m_stats.trim_substeps),
                static_cast<long long>(m_stats.substeps), m_stats.wall_seconds);
}

void TwoWayRun::fail(const std::string& error) {
  m_exchange.finish(protocol::ExitStatus::error, "rotorship-cfd stopped: " + error);
}

}  // namespace rotorship::cfd::coupled
