// Trim to round-off, a 20 s piloted hover at 35 ft, the pilot's return to station, bad trajectories refused.
#include <catch2/catch.hpp>

#include "coupling/units/units.hpp"
#include "flightsim/model/simulation.hpp"
#include "flightsim/pilot/pilot_model.hpp"
#include "flightsim/trim/trim.hpp"

using namespace rotorship::flightsim;
namespace un = rotorship::units;

namespace {
Uh60aModel make_model() {
  AircraftConfig c;
  c.gross_mass = 16000 * un::lb;
  return Uh60aModel(load_uh60a_data(default_uh60a_directory()), c, {});
}
}  // namespace

TEST_CASE("Trim residuals reach round-off in hover and at 100 kt", "[flightsim][trim]") {
  const Uh60aModel model = make_model();
  const Trimmer tr(model, nullptr);
  for (double kt : {0.0, 100.0}) {
    const TrimResult r = tr.trim({Vec3(0, 0, -500 * un::ft), Vec3(kt * un::kt, 0, 0), 0.0});
    INFO("speed " << kt << " kt");
    // accelerations ~ 10 m/s^2 scale, periodicity ~ 0.1 rad scale: 1e-9 is ~1e-10 relative
    CHECK(r.max_acceleration_residual < 1e-9);
    CHECK(r.max_periodicity_residual < 1e-9);
    CHECK(r.iterations < 20);
    // the trim is a trim: re-evaluating it gives the same small residual
    const auto p = tr.passage(r.state, r.controls);
    CHECK(p.mean_acceleration.lpNorm<Eigen::Infinity>() < 1e-9);
  }
}

TEST_CASE("A 20 s no-coupling hover at 35 ft flown by the pilot stays within 1 ft and 1 deg", "[flightsim][pilot]") {
  const Uh60aModel model = make_model();
  const Vec3 station(0, 100 * un::ft, -35 * un::ft);
  const double heading = 270 * un::deg;
  const TrimResult trim = Trimmer(model, nullptr).trim({station, Vec3::Zero(), heading});
  Simulation sim(model, nullptr, trim.state, 0.01);
  PilotModel pilot({}, Trajectory({{0.0, station, heading}}), {trim.controls, trim.roll, trim.pitch});
  double max_dist = 0, max_att = 0;
  for (int n = 0; n < 2000; ++n) {
    const State& x = sim.state();
    const Vec3 e = euler_angles(x);
    const StickInputs u = pilot.controls(sim.time(), sim.position(), sim.velocity_earth(), e, x.segment<3>(idx::rate), 0.01);
    sim.step(u);
    max_dist = std::max(max_dist, (sim.position() - station).norm());
    const Vec3 e1 = euler_angles(sim.state());
    double dpsi = e1.z() - heading;
    max_att = std::max({max_att, std::abs(e1.x() - trim.roll), std::abs(e1.y() - trim.pitch), std::abs(dpsi)});
  }
  CHECK(max_dist < 1.0 * un::ft);
  CHECK(max_att < 1.0 * un::deg);
}

TEST_CASE("The pilot brings the aircraft back to its station after an offset", "[flightsim][pilot]") {
  const Uh60aModel model = make_model();
  const Vec3 station(0, 0, -35 * un::ft);
  const TrimResult trim = Trimmer(model, nullptr).trim({station, Vec3::Zero(), 0.0});
  State x0 = trim.state;
  x0[idx::position] += 3.0;       // 3 m North of the station
  x0[idx::position + 2] -= 1.0;   // 1 m high
  Simulation sim(model, nullptr, x0, 0.01);
  PilotModel pilot({}, Trajectory({{0.0, station, 0.0}}), {trim.controls, trim.roll, trim.pitch});
  for (int n = 0; n < 3000; ++n) {
    const State& x = sim.state();
    sim.step(pilot.controls(sim.time(), sim.position(), sim.velocity_earth(), euler_angles(x), x.segment<3>(idx::rate), 0.01));
  }
  CHECK((sim.position() - station).norm() < 0.5);
}

TEST_CASE("Bad trajectories are rejected", "[flightsim][pilot][errors]") {
  CHECK_THROWS_WITH(Trajectory({}), Catch::Contains("no waypoints"));
  CHECK_THROWS_WITH(Trajectory({{1.0, Vec3::Zero(), 0}, {1.0, Vec3::Zero(), 0}}), Catch::Contains("not after"));
}
