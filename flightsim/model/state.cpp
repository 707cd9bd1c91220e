#include "flightsim/model/state.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rotorship::flightsim {

namespace {

Eigen::Quaterniond quat(const State& x) {
  return Eigen::Quaterniond(x[idx::quaternion], x[idx::quaternion + 1], x[idx::quaternion + 2],
                            x[idx::quaternion + 3]);
}

}  // namespace

Mat3 body_to_earth(const State& x) { return quat(x).normalized().toRotationMatrix(); }

Vec3 euler_angles(const State& x) {
  const Mat3 C = body_to_earth(x);  // C = Rz(psi) Ry(theta) Rx(phi)
  const double theta = std::asin(std::clamp(-C(2, 0), -1.0, 1.0));
  const double phi = std::atan2(C(2, 1), C(2, 2));
  double psi = std::atan2(C(1, 0), C(0, 0));
  if (psi < 0) psi += 2 * std::numbers::pi;
  return Vec3(phi, theta, psi);
}

Eigen::Vector4d quaternion_from_euler(double roll, double pitch, double heading) {
  const Eigen::Quaterniond q = Eigen::AngleAxisd(heading, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
                               Eigen::AngleAxisd(roll, Vec3::UnitX());
  return Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
}

Mat3 earth_to_body(double phi, double theta, double psi) {
  const Eigen::Vector4d q = quaternion_from_euler(phi, theta, psi);
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix().transpose();
}

}  // namespace rotorship::flightsim
