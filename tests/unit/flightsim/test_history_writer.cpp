// history.csv's main-rotor hub columns: the CG plus the body-to-Earth rotation
// of the hub's offset, the offset taken from the UH-60A data the model reads
// (parameters.yaml main_rotor.hub_location and mass_properties.cg_location).
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "coupling/units/units.hpp"
#include "flightsim/io/history_writer.hpp"
#include "tests/unit/flightsim/csv_rows.hpp"
#include "flightsim/model/uh60a_model.hpp"
#include "flightsim/trim/trim.hpp"

using namespace rotorship::flightsim;
namespace un = rotorship::units;
using rotorship::flightsim::test::read_csv_rows;

namespace {


/// Body-to-Earth rotation of the 3-2-1 Euler angles, C = Rz(psi) Ry(theta) Rx(phi),
/// written out here rather than taken from the model.
Mat3 rotation(double phi, double theta, double psi) {
  const double cf = std::cos(phi), sf = std::sin(phi), ct = std::cos(theta), st = std::sin(theta);
  const double cp = std::cos(psi), sp = std::sin(psi);
  Mat3 c;
  c << ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp,  //
      ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp,   //
      -st, sf * ct, cf * ct;
  return c;
}

}  // namespace

TEST_CASE("flightsim: history.csv's hub columns are the CG plus the body-to-Earth rotation of the hub offset",
          "[flightsim][unit]") {
  const Uh60aData data = load_uh60a_data(default_uh60a_directory());
  AircraftConfig cfg;
  cfg.gross_mass = 16000 * un::lb;
  cfg.cg_station_in = {data.mass.cg_station[0], data.mass.cg_station[1]};
  const Uh60aModel model(data, cfg, {});
  // The hub's body offset from the data's stations (FS aft, WL up, BL right; body x
  // forward, y right, z down): for the UH-60A 16.75 in forward, 66.8 in (1.70 m) up.
  const auto& hub = data.rotor.hub_station;
  const auto& cg = data.mass.cg_station;
  const Vec3 offset(-(hub[0] - cg[0]) * un::in, hub[2] * un::in, -(hub[1] - cg[1]) * un::in);
  CHECK(offset.z() < -1.5);

  const TrimResult hover = Trimmer(model, nullptr).trim({Vec3(0, 0, -500 * un::ft), Vec3::Zero(), 0.0});
  State tilted = hover.state;  // rolled, pitched and turned: the offset rotates with the body
  const double phi = 25 * un::deg, theta = -12 * un::deg, psi = 140 * un::deg;
  tilted.segment<4>(idx::quaternion) = quaternion_from_euler(phi, theta, psi);
  tilted.segment<3>(idx::position) = Vec3(120 * un::ft, -75 * un::ft, -60 * un::ft);

  const auto dir = std::filesystem::temp_directory_path() / ("history_hub_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::vector<State> states{hover.state, tilted};
  {
    HistoryWriter w(dir / "history.csv");
    for (std::size_t i = 0; i < states.size(); ++i) {
      ModelOutputs o;
      model.derivative(0.0, states[i], hover.controls, nullptr, &o);
      // the same point the CFD gets as the main rotor's hub
      const Vec3 sent = model.rotor_loads(states[i], o).front().hub_position;
      CHECK((o.main_hub_position - sent).norm() < 1e-12);
      w.write(0.05 * static_cast<double>(i), states[i], hover.controls, o, Waypoint{});
    }
    w.close();
  }
  const auto rows = read_csv_rows(dir / "history.csv");
  std::filesystem::remove_all(dir);
  REQUIRE(rows.size() == states.size());
  // The columns' fourth decimal: half a unit in the CG's and the hub's value each.
  const double printed = 1e-4 + 1e-6;
  // The attitudes the rotation is built from: the hover trim's as printed, the tilted state's as set.
  const std::vector<Vec3> angles{
      Vec3(rows[0].at("roll_deg"), rows[0].at("pitch_deg"), rows[0].at("heading_deg")) * un::deg,
      Vec3(phi, theta, psi)};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    const Vec3 d = rotation(angles[i].x(), angles[i].y(), angles[i].z()) * offset / un::ft;  // Earth, z down, ft
    CHECK(r.at("hub_north_ft") == Approx(r.at("north_ft") + d.x()).margin(printed));
    CHECK(r.at("hub_east_ft") == Approx(r.at("east_ft") + d.y()).margin(printed));
    CHECK(r.at("hub_altitude_ft") == Approx(r.at("altitude_ft") - d.z()).margin(printed));
  }
  // Hover: a few degrees of trim attitude, so the hub is within 1 % of the WL difference above the CG
  // (and no further than the whole offset).
  const double up_ft = (hub[1] - cg[1]) * un::in / un::ft;
  const double hover_rise = rows[0].at("hub_altitude_ft") - rows[0].at("altitude_ft");
  std::printf("hub above the CG: %.3f ft in the hover trim (WL difference %.3f ft)\n", hover_rise, up_ft);
  CHECK(hover_rise > 0.99 * up_ft);
  CHECK(hover_rise < offset.norm() / un::ft + printed);
  // Tilted: the rise is -(C offset)_z = sin(theta) x - sin(phi) cos(theta) y - cos(phi) cos(theta) z
  // (x forward, z down): the nose-down pitch lowers the forward hub, the roll lowers all of it.
  const double rise_ft = (std::sin(theta) * offset.x() - std::sin(phi) * std::cos(theta) * offset.y() -
                          std::cos(phi) * std::cos(theta) * offset.z()) / un::ft;
  CHECK(rows[1].at("hub_altitude_ft") - rows[1].at("altitude_ft") == Approx(rise_ft).margin(printed));
  CHECK(rise_ft < 0.9 * up_ft);
}

TEST_CASE("flightsim: a checkpoint's history with another header is refused, saying to run from the start",
          "[flightsim][unit]") {
  // The 14 columns of the history before the hub's were added.
  const std::string old_text =
      "time_s,north_ft,east_ft,altitude_ft,roll_deg,pitch_deg,heading_deg,lateral_cyclic_in,"
      "longitudinal_cyclic_in,collective_in,pedals_in,thrust_lbf,inflow_ratio,tail_thrust_lbf\n"
      "0.0000,0,0,500,0,0,0,5,5,5,2.69,16000,0.06,1000\n";
  const auto path =
      std::filesystem::temp_directory_path() / ("history_resume_test_" + std::to_string(::getpid()) + ".csv");
  try {
    HistoryWriter w(path, old_text);
    FAIL("an older header was accepted");
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    CHECK(what.find(path.string()) != std::string::npos);
    CHECK(what.find("another header") != std::string::npos);
    CHECK(what.find("from the start") != std::string::npos);
  }
  // the same text under this program's header is taken up
  const std::string head = HistoryWriter::header();
  HistoryWriter ok(path, head + "\n");
  CHECK(ok.text() == head + "\n");
  CHECK(head.ends_with(",tail_thrust_lbf,hub_north_ft,hub_east_ft,hub_altitude_ft,ref_north_ft,ref_east_ft,"
                       "ref_altitude_ft,ref_heading_deg"));
  // the 17 columns before the pilot's reference was added are another header too
  const std::string before_ref = head.substr(0, head.find(",ref_north_ft")) + "\n0.0000,0,0,500\n";
  CHECK_THROWS_WITH(HistoryWriter(path, before_ref), Catch::Contains("another header"));
}
