#pragma once
// A history.csv (or any header-first, comma-separated file of numbers) read
// back as one map of column name -> value per row: the history-writer tests
// check columns by name, as every reader of history.csv does.

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace rotorship::flightsim::test {

inline std::vector<std::map<std::string, double>> read_csv_rows(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line, cell;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::stringstream ss(line); std::getline(ss, cell, ',');) names.push_back(cell);
  std::vector<std::map<std::string, double>> rows;
  while (std::getline(in, line)) {
    std::map<std::string, double> row;
    std::size_t i = 0;
    for (std::stringstream ss(line); std::getline(ss, cell, ',');) row[names.at(i++)] = std::stod(cell);
    rows.push_back(row);
  }
  return rows;
}

}  // namespace rotorship::flightsim::test
