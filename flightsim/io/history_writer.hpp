#pragma once
// history.csv: the quantities of the paper's figures 7-10 and 12-15, in the
// paper's units: time; the CG's position (north_ft, east_ft, altitude_ft) and
// attitude; the four controls; main-rotor thrust, mean inflow ratio and
// tail-rotor thrust; the main-rotor hub's position in the Earth frame
// (hub_north_ft, hub_east_ft, hub_altitude_ft: ModelOutputs::main_hub_position,
// the point the CFD gets as the hub; the flow figures draw the disk there);
// last the pilot's reference at that time (ref_north_ft, ref_east_ft,
// ref_altitude_ft, ref_heading_deg: the CG position and heading the pilot
// model is commanded to hold, PilotModel::path().at(t) -- the hover point, or
// the approach or waypoint path as the pilot interpolates it), so that how
// well the pilot held it (tools/runner/tracking.py) needs nothing but this file.
// Readers go by column name; a new column goes at the end.
// Written to a temporary file in the same directory and renamed over
// history.csv on close(), so a reader never sees half a file. A resumed
// two-way run starts from the text its checkpoint holds (text() at the
// checkpoint's step) and appends to it; a checkpoint whose text has another
// header (an older program's) is refused.

#include <filesystem>
#include <fstream>
#include <string>

#include "flightsim/model/aircraft.hpp"
#include "flightsim/pilot/pilot_model.hpp"

namespace rotorship::flightsim {

class HistoryWriter {
 public:
  /// `resume_from`: the file's text so far (header first); empty: a new file.
  explicit HistoryWriter(std::filesystem::path final_path, const std::string& resume_from = {});
  ~HistoryWriter();
  /// One row; `reference`: the pilot's commanded point at `time` (its path's at(time)).
  void write(double time, const State& x, const StickInputs& u, const ModelOutputs& out, const Waypoint& reference);
  /// Flushes and renames into place; throws std::runtime_error on failure.
  void close();
  static const char* header();
  /// Everything written so far (header and rows).
  const std::string& text() const { return m_text; }

 private:
  std::filesystem::path m_final, m_tmp;
  std::ofstream m_out;
  std::string m_text;
  bool m_closed = false;
};

}  // namespace rotorship::flightsim
