#pragma once
// Parses a unit expression ("kg/m^3", "ft*lbf", "rad/s") into an SI factor and
// a dimension vector, so that "16 kt" reads as 8.2311 m/s and "16 ft" asked
// for as a velocity is an error, never a guess.

#include <array>
#include <string>

#include "case_schema.hpp"

namespace rotorship::casefile {

/// Exponents of length, mass, time, temperature, angle.
using DimensionVector = std::array<int, 5>;

struct ParsedUnit {
  double factor = 1.0;      ///< SI value of one of this unit
  double offset = 0.0;      ///< added after scaling (degC, degF only)
  DimensionVector dims{};   ///< L, M, T, Theta, angle
};

/// Throws std::invalid_argument naming the unknown unit and the known ones.
ParsedUnit parse_unit(const std::string& expression);

DimensionVector dimension_vector(Dimension d);

/// Splits "16 kt" / "16kt" / "-1.5e-3 s" into number and unit text. Throws
/// std::invalid_argument when it does not start with a number.
std::pair<double, std::string> split_number_and_unit(const std::string& text);

}  // namespace rotorship::casefile
