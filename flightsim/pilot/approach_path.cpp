#include "flightsim/pilot/approach_path.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace rotorship::flightsim {

ApproachPath::ApproachPath(ApproachSpec spec) : m_s(spec) {
  auto bad = [](const std::string& m) { throw std::invalid_argument("approach path: " + m); };
  if (!(m_s.distance > 0)) bad("distance must be > 0");
  if (!(m_s.deceleration_time > 0)) bad("deceleration_time must be > 0");
  if (!(m_s.letdown >= 0)) bad("letdown must be >= 0");
  if (m_s.letdown > 0 && !(m_s.letdown_time > 0)) bad("letdown_time must be > 0 when letdown is");
  if (!(m_s.letdown_time >= 0)) bad("letdown_time must be >= 0");
  m_dir = -Vec3(std::cos(m_s.from_bearing), std::sin(m_s.from_bearing), 0.0);
}

double ApproachPath::track() const {
  const double a = std::atan2(m_dir.y(), m_dir.x());
  return a < 0 ? a + 2 * std::numbers::pi : a;
}

Vec3 ApproachPath::position(double t) const {
  const double T = m_s.deceleration_time;
  const double u = std::clamp(t / T, 0.0, 1.0);
  const double r = m_s.distance * (1 - u) * (1 - u);
  const double dh = m_s.start_height * (1 - 3 * u * u + 2 * u * u * u);
  Vec3 p = m_s.hover - r * m_dir;
  p.z() -= dh;
  if (t > T && m_s.letdown > 0) {
    const double w = std::clamp((t - T) / m_s.letdown_time, 0.0, 1.0);
    p.z() += m_s.letdown * 0.5 * (1 - std::cos(std::numbers::pi * w));
  }
  return p;
}

Vec3 ApproachPath::velocity(double t) const {
  const double T = m_s.deceleration_time;
  Vec3 v = Vec3::Zero();
  if (t >= 0 && t < T) {
    const double u = t / T;
    v = start_speed() * (1 - u) * m_dir;
    v.z() = m_s.start_height * 6 * u * (1 - u) / T;  // z down: the height falls
  } else if (t >= T && t < end_time() && m_s.letdown > 0) {
    const double w = (t - T) / m_s.letdown_time;
    v.z() = m_s.letdown * 0.5 * std::numbers::pi * std::sin(std::numbers::pi * w) / m_s.letdown_time;
  }
  return v;
}

Vec3 ApproachPath::acceleration(double t) const {
  const double T = m_s.deceleration_time;
  Vec3 a = Vec3::Zero();
  if (t >= 0 && t < T) {
    const double u = t / T;
    a = -(start_speed() / T) * m_dir;
    a.z() = m_s.start_height * 6 * (1 - 2 * u) / (T * T);
  } else if (t >= T && t < end_time() && m_s.letdown > 0) {
    const double w = (t - T) / m_s.letdown_time;
    a.z() = m_s.letdown * 0.5 * std::numbers::pi * std::numbers::pi * std::cos(std::numbers::pi * w) /
            (m_s.letdown_time * m_s.letdown_time);
  }
  return a;
}

std::vector<Waypoint> ApproachPath::waypoints(double interval) const {
  if (!(interval > 0)) throw std::invalid_argument("approach path: waypoint interval must be > 0");
  std::vector<Waypoint> w;
  const double end = end_time();
  const int n = static_cast<int>(std::ceil(end / interval - 1e-9));
  for (int i = 0; i <= n; ++i) {
    const double t = std::min(i * interval, end);
    if (!w.empty() && !(t > w.back().time)) continue;
    w.push_back({t, position(t), m_s.heading});
  }
  return w;
}

}  // namespace rotorship::flightsim
