#pragma once
// history.csv: the quantities of the paper's figures 7-10 and 12-15, in the
// paper's units. Written to a temporary file in the same directory and
// renamed over history.csv on close(), so a reader never sees half a file.

#include <filesystem>
#include <fstream>

#include "flightsim/model/aircraft.hpp"

namespace rotorship::flightsim {

class HistoryWriter {
 public:
  explicit HistoryWriter(std::filesystem::path final_path);
  ~HistoryWriter();
  void write(double time, const State& x, const StickInputs& u, const ModelOutputs& out);
  /// Flushes and renames into place; throws std::runtime_error on failure.
  void close();
  static const char* header();

 private:
  std::filesystem::path m_final, m_tmp;
  std::ofstream m_out;
  bool m_closed = false;
};

}  // namespace rotorship::flightsim
