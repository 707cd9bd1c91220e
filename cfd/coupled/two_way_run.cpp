#include "cfd/coupled/two_way_run.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "cfd/source/rotor_sources.hpp"

namespace rotorship::cfd::coupled {

namespace {

/// Advances the solver to exactly `target` (s), landing on it with a shortened
/// last sub-step; returns the number of sub-steps.
std::int64_t advance_to(flow::EulerSolver& solver, double target, flow::StepInfo* last) {
  std::int64_t n = 0;
  // Relative tolerance: times are sums of many sub-steps.
  while (solver.time() < target - 1e-12 * std::max(1.0, std::abs(target))) {
    *last = solver.step(target - solver.time());
    ++n;
  }
  return n;
}

std::string hms(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--:--";
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%02ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buf;
}

}  // namespace

TwoWayStats run_two_way(flow::EulerSolver& solver, const sample::PointSampler& sampler, CfdExchange& exchange,
                        const TwoWaySettings& settings, const AfterStep& after_step) {
  const bool root = solver.comm().is_root();
  TwoWayStats stats;
  const auto wall0 = std::chrono::steady_clock::now();
  flow::StepInfo info;

  // 1. Trim: the flight simulation's trim loads, held (swept) for trim_time.
  const protocol::LoadsMessage trim = exchange.receive_trim();
  source::apply_rotor_states(solver.sources(), trim.rotors, solver.time());
  if (root)
    std::printf("two-way: trim loads received (%zu rotors); trim flow for %.3f s\n", trim.rotors.size(),
                settings.trim_time);
  {
    // The trim flow can be thousands of sub-steps: show its progress too.
    const double t_end = solver.time() + settings.trim_time;
    const double t_begin = solver.time();
    const auto trim_wall0 = std::chrono::steady_clock::now();
    while (solver.time() < t_end - 1e-12 * std::max(1.0, std::abs(t_end))) {
      info = solver.step(t_end - solver.time());
      ++stats.trim_substeps;
      if (root && stats.trim_substeps % (10 * settings.progress_every) == 0) {
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - trim_wall0).count();
        const double done = (solver.time() - t_begin) / std::max(settings.trim_time, 1e-300);
        std::printf("trim flow: t %.3f of %.3f s  sub-step %lld  dt %.3e s  CFL %.3f  res %.3e  %.2f sub-steps/s  ETA %s\n",
                    solver.time() - t_begin, settings.trim_time, static_cast<long long>(stats.trim_substeps), info.dt,
                    info.cfl, info.residual, static_cast<double>(stats.trim_substeps) / std::max(wall, 1e-9),
                    hms(wall * (1.0 - done) / std::max(done, 1e-9)).c_str());
        std::fflush(stdout);
      }
    }
  }
  // The coupled clock: flight-sim time t corresponds to CFD time t0 + t.
  const double t0 = solver.time();

  // 2. The coupled steps.
  for (std::int64_t n = 0; n < settings.steps; ++n) {
    const protocol::LoadsMessage loads = exchange.receive_loads(n);
    const double t_start = t0 + loads.time;
    source::apply_rotor_states(solver.sources(), loads.rotors, t_start);
    stats.substeps += advance_to(solver, t_start + settings.coupling_step, &info);
    solver.refresh_derived();
    protocol::VelocitiesMessage v;
    v.step = n;
    v.time = loads.time + settings.coupling_step;
    v.velocity = sampler.velocity(solver, loads.sample_points, sample::PointSampler::Outside::error,
                                  "velocity point requested by the flight simulation at step " + std::to_string(n));
    exchange.send_velocities(v);
    ++stats.coupling_steps;
    if (after_step) after_step(n);

    if (root && ((n + 1) % settings.progress_every == 0 || n + 1 == settings.steps)) {
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      const double rate = static_cast<double>(n + 1) / std::max(wall, 1e-9);
      std::printf("coupled step %lld/%lld  t %.3f s  sub-steps %lld  dt %.3e s  CFL %.3f  res %.3e  %.2f steps/s  ETA %s\n",
                  static_cast<long long>(n + 1), static_cast<long long>(settings.steps), loads.time + settings.coupling_step,
                  static_cast<long long>(stats.substeps), info.dt, info.cfl, info.residual, rate,
                  hms(static_cast<double>(settings.steps - n - 1) / rate).c_str());
      for (const auto& s : solver.sources())
        if (const auto* l = source::rotor_loads(*s)) std::printf("  %s\n", source::format_loads(s->name(), *l).c_str());
      std::fflush(stdout);
    }
  }
  stats.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  exchange.finish(protocol::ExitStatus::ok, "completed " + std::to_string(stats.coupling_steps) + " coupling steps");
  return stats;
}

}  // namespace rotorship::cfd::coupled
