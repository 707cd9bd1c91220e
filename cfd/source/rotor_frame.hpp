#pragma once
// The rotor-fixed frame: a point's radius r, azimuth psi and distance z along
// the shaft from the hub (paper eq. 5's r, psi, z - z0), and the unit vectors
// of a blade at azimuth psi.
//   e_r(psi)    = cos(psi) e_ref + s sin(psi) (e_z x e_ref)     (s: rotation sense)
//   e_lead(psi) = s (e_z x e_r)                                 (direction of blade travel)

#include "cfd/source/momentum_source.hpp"
#include "cfd/source/rotor_params.hpp"

namespace rotorship::cfd::source {

inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 operator*(double s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

/// Rotates v about the unit axis by angle (rad, right-handed): Rodrigues' formula.
Vec3 rotate_about(const Vec3& v, const Vec3& axis, double angle);

struct LocalCoordinates {
  double r = 0.0;    ///< m, distance from the shaft
  double psi = 0.0;  ///< rad in [0, 2 pi), from e_ref in the rotation sense
  double z = 0.0;    ///< m, along the shaft axis (thrust direction) from the hub
};

class RotorFrame {
 public:
  /// Throws std::invalid_argument if the shaft axis is zero or the azimuth
  /// reference is parallel to it.
  RotorFrame(const Vec3& hub, const Vec3& shaft_axis, const Vec3& azimuth_reference, int rotation_sense);

  LocalCoordinates local(const Vec3& point) const;
  Vec3 radial(double psi) const;
  Vec3 lead(double psi) const;  ///< unit vector of blade travel at psi
  const Vec3& axis() const { return m_axis; }
  const Vec3& hub() const { return m_hub; }
  int sense() const { return m_sense; }
  void move_hub(const Vec3& hub) { m_hub = hub; }

 private:
  Vec3 m_hub;
  Vec3 m_axis;   // e_z, thrust direction
  Vec3 m_ref;    // e_ref, psi = 0
  Vec3 m_side;   // s (e_z x e_ref), psi = 90 deg
  int m_sense;
};

}  // namespace rotorship::cfd::source
