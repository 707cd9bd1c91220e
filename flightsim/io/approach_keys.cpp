#include "flightsim/io/approach_keys.hpp"

#include <cmath>
#include <cstdio>

#include "coupling/units/units.hpp"

namespace rotorship::flightsim {

namespace un = rotorship::units;
using casefile::Dimension;

void declare_approach_keys(casefile::Schema& s) {
  const std::string a = "flightsim.trajectory.approach";
  s.section(a, "the approach to a hover over a spot (kind: approach): flightsim/pilot/approach_path.hpp");
  s.quantity(a + ".hover.north", Dimension::length, "hover point, North").required();
  s.quantity(a + ".hover.east", Dimension::length, "hover point, East").required();
  s.quantity(a + ".hover.altitude", Dimension::length, "hover point, CG altitude above the ground (sea)").required();
  s.quantity(a + ".from_bearing", Dimension::angle, "direction from the hover point to the start, clockwise from North")
      .required();
  s.quantity(a + ".distance", Dimension::length, "horizontal distance from the start to the hover point")
      .required()
      .positive();
  s.quantity(a + ".start_height", Dimension::length, "start above the hover point").defaults("0 ft");
  s.quantity(a + ".deceleration_time", Dimension::time,
             "time from the start speed to the hover (linear deceleration: start speed = 2 distance / time)")
      .required()
      .positive();
  s.quantity(a + ".letdown", Dimension::length, "sink after the hover").defaults("0 ft").at_least(0.0);
  s.quantity(a + ".letdown_time", Dimension::time, "time of the sink (a half cosine)").defaults("0 s").at_least(0.0);
  s.quantity(a + ".heading", Dimension::angle, "heading held throughout").required();
  s.quantity(a + ".waypoint_interval", Dimension::time, "sampling of the path for the pilot")
      .defaults("0.1 s")
      .positive();
}

ApproachPath approach_from_case(const casefile::CaseFile& c) {
  const std::string a = "flightsim.trajectory.approach";
  ApproachSpec s;
  s.hover = Vec3(c.quantity(a + ".hover.north"), c.quantity(a + ".hover.east"), -c.quantity(a + ".hover.altitude"));
  s.from_bearing = c.quantity(a + ".from_bearing");
  s.distance = c.quantity(a + ".distance");
  s.start_height = c.quantity(a + ".start_height");
  s.deceleration_time = c.quantity(a + ".deceleration_time");
  s.letdown = c.quantity(a + ".letdown");
  s.letdown_time = c.quantity(a + ".letdown_time");
  s.heading = c.quantity(a + ".heading");
  try {
    return ApproachPath(s);
  } catch (const std::invalid_argument& e) {
    throw casefile::CaseError({{c.path().string(), 0, 0, a, "", e.what()}});
  }
}

void check_approach_start(const casefile::CaseFile& c, const ApproachPath& path, const Vec3& p, double heading,
                          double speed, double track) {
  std::vector<casefile::CaseProblem> problems;
  auto num = [](double v, const char* unit) {
    char b[64];
    std::snprintf(b, sizeof b, "%.3f %s", v, unit);
    return std::string(b);
  };
  auto add = [&](const std::string& key, const std::string& is, const std::string& must) {
    casefile::CaseProblem q;
    q.file = c.path().string();
    q.key = key;
    q.value = is;
    q.message = "must be the approach's start, " + must + " (flightsim.trajectory.approach)";
    problems.push_back(q);
  };
  const Vec3 s = path.start();
  auto angle_off = [](double x, double y) { return std::abs(std::remainder(x - y, 2 * M_PI)); };
  if (std::abs(p.x() - s.x()) > 0.3) add("flightsim.initial.north", num(p.x() / un::ft, "ft"), num(s.x() / un::ft, "ft"));
  if (std::abs(p.y() - s.y()) > 0.3) add("flightsim.initial.east", num(p.y() / un::ft, "ft"), num(s.y() / un::ft, "ft"));
  if (std::abs(p.z() - s.z()) > 0.3)
    add("flightsim.initial.altitude", num(-p.z() / un::ft, "ft"), num(-s.z() / un::ft, "ft"));
  if (angle_off(heading, path.spec().heading) > 0.1 * un::deg)
    add("flightsim.initial.heading", num(heading / un::deg, "deg"), num(path.spec().heading / un::deg, "deg"));
  if (std::abs(speed - path.start_speed()) > 0.05 * un::kt)
    add("flightsim.trim.ground_speed", num(speed / un::kt, "kt"), num(path.start_speed() / un::kt, "kt"));
  if (angle_off(track, path.track()) > 0.1 * un::deg)
    add("flightsim.trim.track", num(track / un::deg, "deg"), num(path.track() / un::deg, "deg"));
  if (!problems.empty()) throw casefile::CaseError(std::move(problems));
}

}  // namespace rotorship::flightsim
