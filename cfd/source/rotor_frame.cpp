#include "cfd/source/rotor_frame.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace rotorship::cfd::source {

Vec3 rotate_about(const Vec3& v, const Vec3& axis, double angle) {
  // Rodrigues: v cos a + (k x v) sin a + k (k.v)(1 - cos a)
  const double c = std::cos(angle), s = std::sin(angle);
  const Vec3 kxv = cross(axis, v);
  const double kv = dot(axis, v);
  return {v[0] * c + kxv[0] * s + axis[0] * kv * (1.0 - c),
          v[1] * c + kxv[1] * s + axis[1] * kv * (1.0 - c),
          v[2] * c + kxv[2] * s + axis[2] * kv * (1.0 - c)};
}

RotorFrame::RotorFrame(const Vec3& hub, const Vec3& shaft_axis, const Vec3& azimuth_reference, int rotation_sense)
    : m_hub(hub), m_sense(rotation_sense >= 0 ? 1 : -1) {
  const double n = std::sqrt(dot(shaft_axis, shaft_axis));
  if (!(n > 0.0)) throw std::invalid_argument("rotor frame: shaft axis is the zero vector");
  m_axis = (1.0 / n) * shaft_axis;
  Vec3 ref = azimuth_reference - dot(azimuth_reference, m_axis) * m_axis;
  const double nr = std::sqrt(dot(ref, ref));
  if (!(nr > 1e-9 * std::sqrt(dot(azimuth_reference, azimuth_reference))) || !(nr > 0.0))
    throw std::invalid_argument("rotor frame: azimuth reference is parallel to the shaft axis");
  m_ref = (1.0 / nr) * ref;
  m_side = static_cast<double>(m_sense) * cross(m_axis, m_ref);
}

LocalCoordinates RotorFrame::local(const Vec3& point) const {
  const Vec3 d = point - m_hub;
  LocalCoordinates l;
  l.z = dot(d, m_axis);
  const double x = dot(d, m_ref), y = dot(d, m_side);
  l.r = std::hypot(x, y);
  l.psi = std::atan2(y, x);
  if (l.psi < 0.0) l.psi += 2.0 * std::numbers::pi;
  return l;
}

Vec3 RotorFrame::radial(double psi) const { return std::cos(psi) * m_ref + std::sin(psi) * m_side; }

Vec3 RotorFrame::lead(double psi) const { return -std::sin(psi) * m_ref + std::cos(psi) * m_side; }

}  // namespace rotorship::cfd::source
