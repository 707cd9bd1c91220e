#include "flightsim/gust/air_velocity_field.hpp"

#include <cmath>
#include <stdexcept>

#include "coupling/units/units.hpp"

namespace rotorship::flightsim {

SteadyWind::SteadyWind(SteadyWindParams p) : m_p(p) {
  // blowing FROM direction d means moving TOWARDS d + 180 deg
  m_dir = Vec3(-std::cos(p.from_direction), -std::sin(p.from_direction), 0.0);
  if (p.profile != WindProfile::uniform && !(p.reference_height > 0))
    throw std::invalid_argument("wind.reference_height must be > 0 for a power-law or log-law profile");
  if (p.profile == WindProfile::log_law && !(p.roughness_length > 0 && p.roughness_length < p.reference_height))
    throw std::invalid_argument("wind.roughness_length must be > 0 and below wind.reference_height for a log-law profile");
}

Vec3 SteadyWind::at(const Vec3& point) const {
  const double h = -point.z();
  double factor = 1.0;
  switch (m_p.profile) {
    case WindProfile::uniform: break;
    case WindProfile::power_law:
      factor = h > 0 ? std::pow(h / m_p.reference_height, m_p.power_law_exponent) : 0.0;
      break;
    case WindProfile::log_law:
      factor = h > m_p.roughness_length
                   ? std::log(h / m_p.roughness_length) / std::log(m_p.reference_height / m_p.roughness_length)
                   : 0.0;
      break;
  }
  return m_p.speed * factor * m_dir;
}

void SteadyWind::sample(std::span<const Vec3> points, double, std::span<Vec3> out) const {
  if (m_p.profile == WindProfile::uniform) {
    const Vec3 v = m_p.speed * m_dir;
    for (std::size_t i = 0; i < points.size(); ++i) out[i] = v;
    return;
  }
  for (std::size_t i = 0; i < points.size(); ++i) out[i] = at(points[i]);
}

std::string SteadyWind::describe() const {
  return "steady wind " + std::to_string(m_p.speed * units::per_kt) + " kt from " +
         std::to_string(m_p.from_direction * units::per_deg) + " deg";
}

void ExchangedVelocities::sample(std::span<const Vec3> points, double, std::span<Vec3> out) const {
  if (m_v.size() != points.size())
    throw std::runtime_error("two-way coupling: the CFD returned " + std::to_string(m_v.size()) +
                             " velocities, the flight simulation samples " + std::to_string(points.size()) +
                             " points");
  for (std::size_t i = 0; i < points.size(); ++i) out[i] = m_v[i];
}

}  // namespace rotorship::flightsim
