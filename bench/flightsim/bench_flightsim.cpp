// rotorship-bench-flightsim [SECONDS] [REPEATS]: real-time factor of the
// standalone model (simulated seconds per wall second) for a piloted hover at
// 0.01 s steps, 1 RK4 step each, still air; median of the repeats.
// Prints the median per CPU second too (the machine may be shared), and
// realtime_factor=... (wall clock) as its last line.

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "coupling/units/units.hpp"
#include "flightsim/model/simulation.hpp"
#include "flightsim/pilot/pilot_model.hpp"
#include "flightsim/trim/trim.hpp"

namespace fs = rotorship::flightsim;
namespace un = rotorship::units;

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 60.0;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 5;
  fs::AircraftConfig cfg;
  cfg.gross_mass = 16000 * un::lb;
  const fs::Uh60aModel model(fs::load_uh60a_data(fs::default_uh60a_directory()), cfg, {});
  const fs::Vec3 station(0, 0, -35 * un::ft);
  const fs::TrimResult trim = fs::Trimmer(model, nullptr).trim({station, fs::Vec3::Zero(), 0.0});
  const long steps = std::lround(seconds / 0.01);
  std::vector<double> factors, cpu_factors;
  for (int r = 0; r < repeats; ++r) {
    fs::Simulation sim(model, nullptr, trim.state, 0.01, 1);
    fs::PilotModel pilot({}, fs::Trajectory({{0.0, station, 0.0}}), {trim.controls, trim.roll, trim.pitch});
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    for (long n = 0; n < steps; ++n) {
      const fs::State& x = sim.state();
      sim.step(pilot.controls(sim.time(), sim.position(), sim.velocity_earth(), fs::euler_angles(x),
                              x.segment<3>(fs::idx::rate), 0.01));
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    factors.push_back(seconds / wall);
    cpu_factors.push_back(seconds / cpu);
    std::printf("repeat %d: %.1f s simulated in %.3f s wall (%.3f s CPU), %.0fx real time\n", r + 1, seconds, wall, cpu,
                seconds / wall);
  }
  std::sort(factors.begin(), factors.end());
  std::sort(cpu_factors.begin(), cpu_factors.end());
  // on a loaded machine the wall figure undercounts; the CPU-time figure is the same ratio per CPU second
  std::printf("median per CPU second: %.0fx real time\n", cpu_factors[cpu_factors.size() / 2]);
  std::printf("realtime_factor=%.0f\n", factors[factors.size() / 2]);
}
