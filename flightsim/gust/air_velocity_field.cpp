#include "flightsim/gust/air_velocity_field.hpp"

#include <cmath>
#include <stdexcept>

#include "coupling/units/units.hpp"

namespace rotorship::flightsim {

SteadyWind::SteadyWind(wind::WindProfile p) : m_p(p) { m_p.check(); }

Vec3 SteadyWind::at(const Vec3& point) const {
  const auto u = m_p.velocity_at_z(point.z());
  return Vec3(u[0], u[1], u[2]);
}

void SteadyWind::sample(std::span<const Vec3> points, double, std::span<Vec3> out) const {
  if (m_p.kind == wind::WindProfile::Kind::uniform) {
    const Vec3 v = at(Vec3::Zero());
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
