// history.csv's pilot reference (ref_north_ft, ref_east_ft, ref_altitude_ft,
// ref_heading_deg): written from the pilot model's own path, as
// rotorship-flightsim does (flightsim/app/main.cpp: PilotModel built from the
// case's waypoints, HistoryWriter::write(..., pilot.path().at(t))), it is the
// case's hover point for station keeping and, for the LHA approach, the
// analytic ApproachPath::position(t) the waypoints sample: exact (to the
// columns' four decimals) at the waypoints, and within the chord error of
// linear interpolation, max|a| h^2 / 8 for waypoint spacing h, between them.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "coupling/units/units.hpp"
#include "flightsim/io/approach_keys.hpp"
#include "flightsim/io/flightsim_keys.hpp"
#include "flightsim/io/history_writer.hpp"
#include "tests/unit/flightsim/csv_rows.hpp"
#include "flightsim/model/state.hpp"
#include "flightsim/pilot/pilot_model.hpp"

using namespace rotorship::flightsim;
namespace un = rotorship::units;
using rotorship::flightsim::test::read_csv_rows;
namespace cf = rotorship::casefile;

namespace {


/// Writes rows every `dt` s over [0, duration] with the pilot's reference, as the
/// flight loop does, and reads them back. The aircraft state is level at the
/// origin: only the reference columns are under test.
std::vector<std::map<std::string, double>> history_of(const FlightsimCase& c, double duration, double dt) {
  const PilotModel pilot(c.gains, Trajectory(c.waypoints), {});
  State x = State::Zero(StateLayout{}.count());
  x.segment<4>(idx::quaternion) = quaternion_from_euler(0, 0, 0);
  const auto dir = std::filesystem::temp_directory_path() / ("history_ref_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  {
    HistoryWriter w(dir / "history.csv");
    const long n = std::lround(duration / dt);
    for (long i = 0; i <= n; ++i) {
      const double t = static_cast<double>(i) * dt;
      w.write(t, x, {}, ModelOutputs{}, pilot.path().at(t));
    }
    w.close();
  }
  auto rows = read_csv_rows(dir / "history.csv");
  std::filesystem::remove_all(dir);
  return rows;
}

const double k_printed = 0.5e-4 + 1e-9;  // half the columns' last decimal

}  // namespace

TEST_CASE("flightsim: history.csv's reference in station keeping is the case's hover point at every row",
          "[flightsim][unit]") {
  const auto file = cf::CaseFile::load(std::filesystem::path(ROTORSHIP_SOURCE_DIR) / "cases/hangar-coupled/tiny.yaml",
                                       flightsim_schema());
  REQUIRE(file.text("flightsim.trajectory.kind") == "station-keeping");
  const auto rows = history_of(read_flightsim_case(file), 3.0, 0.05);
  REQUIRE(rows.size() == 61);
  // the hover point as the case file gives it, in its own units
  const double north = file.quantity("flightsim.initial.north") / un::ft;
  const double east = file.quantity("flightsim.initial.east") / un::ft;
  const double altitude = file.quantity("flightsim.initial.altitude") / un::ft;
  const double heading = file.quantity("flightsim.initial.heading") / un::deg;
  for (const auto& r : rows) {
    INFO("t = " << r.at("time_s") << " s");
    CHECK(r.at("ref_north_ft") == Approx(north).margin(k_printed));
    CHECK(r.at("ref_east_ft") == Approx(east).margin(k_printed));
    CHECK(r.at("ref_altitude_ft") == Approx(altitude).margin(k_printed));
    CHECK(r.at("ref_heading_deg") == Approx(heading).margin(k_printed));
  }
}

TEST_CASE("flightsim: history.csv's reference on the LHA approach is the approach path at the row's time",
          "[flightsim][unit]") {
  const auto file = cf::CaseFile::load(std::filesystem::path(ROTORSHIP_SOURCE_DIR) / "cases/ship-lha/approach.yaml",
                                       flightsim_schema());
  const ApproachPath path = approach_from_case(file);
  const double h = file.quantity("flightsim.trajectory.approach.waypoint_interval");
  const double dt = 0.05;  // output rows: every other one on a waypoint (h = 0.1 s)
  REQUIRE(std::abs(h / dt - std::round(h / dt)) < 1e-9);
  const double duration = path.end_time() + 2.0;  // and held after the end
  const auto rows = history_of(read_flightsim_case(file), duration, dt);
  REQUIRE(rows.size() == static_cast<std::size_t>(std::lround(duration / dt)) + 1);

  double a_max = 0;  // m/s^2, the path's largest acceleration (sampled finely)
  for (double t = 0; t <= path.end_time(); t += 1e-3) a_max = std::max(a_max, path.acceleration(t).norm());
  const double chord = a_max * h * h / 8 / un::ft;  // ft, linear interpolation between waypoints
  INFO("chord error bound " << chord << " ft");
  CHECK(chord < 0.01);
  std::size_t on_nodes = 0;
  for (const auto& r : rows) {
    const double t = r.at("time_s");
    const bool node = std::abs(t / h - std::round(t / h)) < 1e-6 || t >= path.end_time();
    on_nodes += node ? 1 : 0;
    const double tol = k_printed + (node ? 1e-9 : chord);
    const Vec3 p = path.position(t) / un::ft;
    INFO("t = " << t << " s");
    CHECK(r.at("ref_north_ft") == Approx(p.x()).margin(tol));
    CHECK(r.at("ref_east_ft") == Approx(p.y()).margin(tol));
    CHECK(r.at("ref_altitude_ft") == Approx(-p.z()).margin(tol));
    CHECK(r.at("ref_heading_deg") == Approx(path.spec().heading / un::deg).margin(k_printed));
  }
  CHECK(on_nodes > rows.size() / 2);
  // the path moves: 420 ft over the ground from the start to the hover point
  const Vec3 d = (path.start() - path.position(path.end_time())) / un::ft;
  CHECK(std::hypot(rows.front().at("ref_north_ft") - rows.back().at("ref_north_ft"),
                   rows.front().at("ref_east_ft") - rows.back().at("ref_east_ft")) ==
        Approx(std::hypot(d.x(), d.y())).margin(1e-3));
  CHECK(std::hypot(d.x(), d.y()) == Approx(420.0).margin(1e-6));
}
