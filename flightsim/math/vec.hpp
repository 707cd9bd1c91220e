#pragma once
// Small fixed-size linear algebra used by the flight model (Eigen).

#include <Eigen/Dense>

namespace rotorship::flightsim {

// Eigen's default constructor leaves the coefficients uninitialised, and so
// does `Vec3 v{};` (value-initialisation calls that constructor): members that
// need a value say `= Vec3::Zero()`.
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

/// Rotation matrix from Earth (x North, y East, z down) to body axes for 3-2-1
/// Euler angles: C_be = R_x(phi) R_y(theta) R_z(psi) (Stevens & Lewis 2003, eq. 1.3-20).
Mat3 earth_to_body(double phi, double theta, double psi);

}  // namespace rotorship::flightsim
