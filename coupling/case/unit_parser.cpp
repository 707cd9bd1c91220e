#include "unit_parser.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string_view>

#include "coupling/units/units.hpp"

namespace rotorship::casefile {
namespace {

namespace u = rotorship::units;

struct UnitEntry {
  double factor;
  DimensionVector dims;
  double offset = 0.0;
};

constexpr DimensionVector L{1, 0, 0, 0, 0}, M{0, 1, 0, 0, 0}, T{0, 0, 1, 0, 0},
    K{0, 0, 0, 1, 0}, A{0, 0, 0, 0, 1}, ONE{0, 0, 0, 0, 0};

DimensionVector add(DimensionVector a, const DimensionVector& b, int sign = 1) {
  for (std::size_t i = 0; i < a.size(); ++i) a[i] += sign * b[i];
  return a;
}

const std::map<std::string, UnitEntry, std::less<>>& unit_table() {
  static const auto table = [] {
    const DimensionVector velocity = add(L, T, -1);
    const DimensionVector force = add(add(M, L), add(T, T), -1);
    const DimensionVector pressure = add(force, add(L, L), -1);
    const DimensionVector energy = add(force, L);
    const DimensionVector power = add(energy, T, -1);
    std::map<std::string, UnitEntry, std::less<>> t{
        {"m", {1.0, L}},          {"cm", {1e-2, L}},      {"mm", {1e-3, L}},
        {"km", {1e3, L}},         {"ft", {u::ft, L}},     {"in", {u::in, L}},
        {"nmi", {u::nmi, L}},     {"s", {1.0, T}},        {"ms", {1e-3, T}},
        {"us", {1e-6, T}},        {"min", {60.0, T}},     {"h", {3600.0, T}},
        {"kg", {1.0, M}},         {"g", {1e-3, M}},       {"lb", {u::lb, M}},
        {"slug", {u::slug, M}},   {"N", {1.0, force}},    {"kN", {1e3, force}},
        {"lbf", {u::lbf, force}}, {"Pa", {1.0, pressure}}, {"hPa", {1e2, pressure}},
        {"kPa", {1e3, pressure}}, {"MPa", {1e6, pressure}}, {"bar", {1e5, pressure}},
        {"psf", {u::psf, pressure}}, {"psi", {u::psf * 144.0, pressure}},
        {"atm", {101325.0, pressure}}, {"J", {1.0, energy}}, {"W", {1.0, power}},
        {"kW", {1e3, power}},     {"hp", {u::hp, power}}, {"K", {1.0, K}},
        {"degC", {1.0, K, 273.15}}, {"degF", {5.0 / 9.0, K, 273.15 - 32.0 * 5.0 / 9.0}},
        {"rad", {1.0, A}},        {"deg", {u::deg, A}},   {"rev", {2.0 * std::numbers::pi, A}},
        {"rpm", {u::rpm, add(A, T, -1)}}, {"Hz", {1.0, add(ONE, T, -1)}},
        {"kt", {u::kt, velocity}}, {"kts", {u::kt, velocity}},
        {"mph", {1609.344 / 3600.0, velocity}}, {"kph", {1.0 / 3.6, velocity}},
    };
    return t;
  }();
  return table;
}

std::string known_units() {
  std::string s;
  for (const auto& [name, entry] : unit_table()) {
    if (!s.empty()) s += ", ";
    s += name;
  }
  return s;
}

std::string trim(std::string_view v) {
  while (!v.empty() && std::isspace(static_cast<unsigned char>(v.front()))) v.remove_prefix(1);
  while (!v.empty() && std::isspace(static_cast<unsigned char>(v.back()))) v.remove_suffix(1);
  return std::string(v);
}

}  // namespace

ParsedUnit parse_unit(const std::string& expression) {
  const std::string expr = trim(expression);
  if (expr.empty()) throw std::invalid_argument("no unit");
  ParsedUnit result;
  int sign = 1;  // +1 after '*' or at the start, -1 after '/'
  std::size_t i = 0;
  bool first = true;
  int terms = 0;
  bool has_offset_unit = false;
  while (i < expr.size()) {
    // One term: a name (or the numeral 1 in "1/s") with an optional ^exponent.
    std::size_t j = i;
    while (j < expr.size() && expr[j] != '*' && expr[j] != '/' && expr[j] != '^' && expr[j] != ' ') ++j;
    const std::string name = expr.substr(i, j - i);
    int exponent = 1;
    if (j < expr.size() && expr[j] == '^') {
      std::size_t k = j + 1;
      if (k < expr.size() && (expr[k] == '-' || expr[k] == '+')) ++k;
      while (k < expr.size() && std::isdigit(static_cast<unsigned char>(expr[k]))) ++k;
      const auto [p, ec] = std::from_chars(expr.data() + j + 1 + (expr[j + 1] == '+'), expr.data() + k, exponent);
      if (ec != std::errc() || p != expr.data() + k || k == j + 1)
        throw std::invalid_argument("bad exponent in unit '" + expr + "'");
      j = k;
    }
    if (name == "1" && first) {
      // "1/s": the numeral stands for no unit.
    } else {
      const auto it = unit_table().find(name);
      if (it == unit_table().end())
        throw std::invalid_argument("unknown unit '" + name + "' in '" + expr + "' (known: " + known_units() + ")");
      if (it->second.offset != 0.0) has_offset_unit = true;
      result.factor *= std::pow(it->second.factor, sign * exponent);
      for (std::size_t d = 0; d < result.dims.size(); ++d) result.dims[d] += sign * exponent * it->second.dims[d];
      result.offset = it->second.offset;
      ++terms;
    }
    first = false;
    while (j < expr.size() && expr[j] == ' ') ++j;
    if (j >= expr.size()) break;
    if (expr[j] == '*') sign = 1;
    else if (expr[j] == '/') sign = -1;
    else throw std::invalid_argument("unexpected '" + std::string(1, expr[j]) + "' in unit '" + expr + "'");
    i = j + 1;
    while (i < expr.size() && expr[i] == ' ') ++i;
    if (i >= expr.size()) throw std::invalid_argument("unit '" + expr + "' ends with an operator");
  }
  if (has_offset_unit && terms != 1)
    throw std::invalid_argument("degC and degF stand alone (use K in compound units): '" + expr + "'");
  if (!has_offset_unit) result.offset = 0.0;
  return result;
}

DimensionVector dimension_vector(Dimension d) {
  const DimensionVector velocity = add(L, T, -1);
  const DimensionVector force = add(add(M, L), add(T, T), -1);
  const DimensionVector moment = add(force, L);
  switch (d) {
    case Dimension::dimensionless: return ONE;
    case Dimension::length: return L;
    case Dimension::area: return add(L, L);
    case Dimension::volume: return add(add(L, L), L);
    case Dimension::velocity: return velocity;
    case Dimension::acceleration: return add(velocity, T, -1);
    case Dimension::time: return T;
    case Dimension::angle: return A;
    case Dimension::angular_rate: return add(A, T, -1);
    case Dimension::mass: return M;
    case Dimension::force: return force;
    case Dimension::moment: return moment;
    case Dimension::pressure: return add(force, add(L, L), -1);
    case Dimension::density: return add(M, add(add(L, L), L), -1);
    case Dimension::temperature: return K;
    case Dimension::power: return add(moment, T, -1);
    case Dimension::inertia: return add(M, add(L, L));
    case Dimension::stiffness_angular: return add(moment, A, -1);
    case Dimension::damping_angular: return add(add(moment, T), A, -1);
    case Dimension::frequency: return add(ONE, T, -1);
  }
  return ONE;
}

std::pair<double, std::string> split_number_and_unit(const std::string& text) {
  const std::string s = trim(text);
  const char* begin = s.data();
  const char* end = s.data() + s.size();
  const char* start = begin + ((begin != end && *begin == '+') ? 1 : 0);
  double value = 0.0;
  const auto [p, ec] = std::from_chars(start, end, value);
  if (ec != std::errc() || p == start)
    throw std::invalid_argument("'" + s + "' does not start with a number");
  if (!std::isfinite(value)) throw std::invalid_argument("'" + s + "' is not a finite number");
  return {value, trim(std::string_view(p, static_cast<std::size_t>(end - p)))};
}

}  // namespace rotorship::casefile
