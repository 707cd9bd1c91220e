#pragma once
// The flightsim.* section of a case file: declared once here (tools can
// compose the whole schema), read into a typed struct in one place.

#include <cstdint>
#include <string>
#include <vector>

#include "coupling/case/case_file.hpp"
#include "coupling/case/case_schema.hpp"
#include "flightsim/gust/air_velocity_field.hpp"
#include "flightsim/pilot/pilot_model.hpp"

namespace rotorship::flightsim {

void declare_flightsim_keys(casefile::Schema& schema);
/// declare_common_keys + declare_flightsim_keys + the cfd section owned elsewhere.
casefile::Schema flightsim_schema();

struct FlightsimCase {
  std::string name;
  std::string mode;                ///< none | one-way | two-way
  double step = 0.01, duration = 0;  ///< s
  double peer_timeout = 120;       ///< s
  double startup_timeout = 600;    ///< s, counted from the program's start
  std::int64_t checkpoint_interval = 100;  ///< coupling steps between checkpoints (two-way; 0: none)
  std::string exchange_dir, airwake_database;
  std::string aircraft_data;       ///< directory; empty = shipped data
  double gross_mass = 0;           ///< kg
  double cg_fs_in = 358.0, cg_wl_in = 248.2;
  double density = 1.225, speed_of_sound = 340.294;
  wind::WindProfile wind;
  Vec3 initial_position = Vec3::Zero();  ///< Earth frame, m (z down)
  double initial_heading = 0;
  double ground_speed = 0, track = 0;    ///< trim flight path, m/s and rad
  bool ground_effect = false;
  bool yawed_flow = false;  ///< GENHEL's yawed-flow sections (ModelOptions::yawed_flow)
  int substeps = 1;
  double output_interval = 0.05;
  PilotGains gains;
  bool pilot_on = true;
  std::vector<Waypoint> waypoints;       ///< station keeping: the initial point only
};

FlightsimCase read_flightsim_case(const casefile::CaseFile& c);

}  // namespace rotorship::flightsim
