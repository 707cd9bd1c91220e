#pragma once
// Newton trim with the rotor periodic over one blade passage, and numerical
// linearisation about a trim.
//
// Trim unknowns: the four sticks, roll and pitch (heading and the flight-path
// velocity are given), and the rotor's states at azimuth 0 (N blades x flap, lag
// and rates; Pitt-Peters lambda0, 1s, 1c; tail-rotor inflow; dynamic-twist load,
// its residual scaled by 1e4 N). Residuals: the
// six body accelerations averaged over one blade passage (azimuth 0 to 2 pi/N,
// RK4 with the body held at the trim condition), and the rotor's periodicity:
// after one passage blade k must be where blade k+1 started (the N blades are
// identical), the inflow states where they started. This is the "rotor averaged
// over azimuth" trim of GENHEL (trimmer.jl averages 10 azimuths of one passage),
// done as a shooting problem so that the residuals go to round-off.
//
// Linearisation: quasi-static rotor (for each perturbed body state or control
// the rotor is re-trimmed to its periodic solution), central differences:
//   x = [u v w p q r phi theta psi], u = [lat lon col ped] (in);
//   A = d x'/d x, B = d x'/d u, with the Euler-angle kinematics
//   phi' = p + (q s phi + r c phi) t theta, theta' = q c phi - r s phi, psi' = (q s phi + r c phi)/c theta.

#include <Eigen/Dense>
#include <string>

#include "flightsim/model/aircraft.hpp"

namespace rotorship::flightsim {

struct TrimTarget {
  Vec3 position = Vec3::Zero();       ///< Earth frame, m
  Vec3 velocity_earth = Vec3::Zero(); ///< inertial (ground) velocity, Earth frame, m/s
  double heading = 0;                 ///< rad
};

struct TrimSettings {
  int steps_per_passage = 8;   ///< RK4 steps over one blade passage (15 deg/step is the 0.01 s step)
  int max_iterations = 40;
  double tolerance = 1e-9;     ///< max |residual| (m/s^2, rad/s^2, rad, rad/s)
  int relaxation_passages = 24;
};

struct TrimResult {
  StickInputs controls;
  double roll = 0, pitch = 0;
  State state;                   ///< periodic state at azimuth 0 (body at the trim condition)
  Eigen::VectorXd residual;      ///< [6 mean accelerations (m/s^2, rad/s^2), rotor_states() periodicity]
  double max_acceleration_residual = 0;  ///< max |mean acceleration| component
  double max_periodicity_residual = 0;
  int iterations = 0;
  bool converged = false;
  // passage means at the trim
  double thrust = 0, ct = 0, lambda0 = 0, tail_thrust = 0, tail_torque = 0, torque = 0, stabilator = 0;
  double coning = 0, flap_1c = 0, flap_1s = 0;
};

class Trimmer {
 public:
  Trimmer(const Aircraft& model, const AirVelocityField* field, TrimSettings settings = {});
  /// Throws std::runtime_error naming the condition if Newton does not converge.
  TrimResult trim(const TrimTarget& target, const TrimResult* guess = nullptr) const;

  struct Linear {
    Eigen::Matrix<double, 9, 9> A;
    Eigen::Matrix<double, 9, 4> B;
    Eigen::VectorXcd eigenvalues;
  };
  Linear linearise(const TrimResult& trim) const;
  /// Writes A, B and the eigenvalues as text.
  static std::string format_linear(const Linear& lin);

  /// Mean body accelerations over one passage and the periodicity error, for a
  /// body state and controls (exposed for tests).
  struct Passage {
    Eigen::Matrix<double, 6, 1> mean_acceleration;
    RotorVector periodicity;
    double thrust = 0, ct = 0, tail_thrust = 0, tail_torque = 0, torque = 0, stabilator = 0;
  };
  Passage passage(const State& x0, const StickInputs& u) const;

 private:
  const Aircraft& m_model;
  const AirVelocityField* m_field;
  TrimSettings m_settings;
};

/// The rotor states (layout.rotor_states()) <-> the state vector.
RotorVector rotor_part(const StateLayout& layout, const State& x);
void set_rotor_part(const StateLayout& layout, State& x, const RotorVector& r);

}  // namespace rotorship::flightsim
