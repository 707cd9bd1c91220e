#pragma once
// What trim, the time marching, the pilot loop and the coupling messages need
// of a flight model: x' = f(t, x, controls), the points where it samples the
// air, and its rotors as the CFD sees them. Uh60aModel is the one implementation;
// a new aircraft implements this class (README.md, "Layout").
//
// Equations of motion of the whole aircraft (mass m, inertia J about the CG):
//   v' = F/m + C_be g - w x v,  w' = J^-1 (M - w x J w),
//   q' = q (x) (0, w)/2,  r_e' = C_eb v   (Stevens & Lewis 2003, sec. 1.8).

#include <array>
#include <string>
#include <vector>

#include "flightsim/airframe/fuselage.hpp"
#include "flightsim/gust/air_velocity_field.hpp"
#include "flightsim/model/state.hpp"
#include "flightsim/rotor/control_mixing.hpp"

namespace rotorship::flightsim {

/// Mass, CG and atmosphere of one case; filled from the case file (or tests).
struct AircraftConfig {
  double gross_mass = 0;         ///< kg
  std::array<double, 2> cg_station_in{358.0, 248.2};  ///< FS, WL in inches
  double density = 1.225;        ///< kg/m^3
  double speed_of_sound = 340.294;  ///< m/s
  double gravity = 9.80665;      ///< m/s^2
};

struct ModelOptions {
  bool pitt_peters = true;       ///< off in two-way coupling (the CFD supplies the induced flow)
  bool rotor_wash = true;        ///< rotor-wash interference tables on fuselage, tails, tail rotor
  bool ground_effect = false;    ///< Cheeseman-Bennett factor on the uniform inflow (mode none only)
  double ground_z = 0.0;         ///< Earth z of the ground plane, m
  /// GENHEL's yawed-flow transformation at the blade sections (rotor/airfoil.hpp). Off by
  /// default: it costs ~35 % of the model's speed (below the 1000x real-time goal) and moves
  /// the trim little (0.00 in in hover, +0.08 in collective at 80 kt, +0.38 in at 140 kt).
  bool yawed_flow = false;
};

/// Diagnostics of one evaluation (forces in body axes, about the CG).
struct ModelOutputs {
  AeroLoads main_rotor, tail_rotor, fuselage, horizontal_tail, vertical_tail;
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
  double thrust = 0, ct = 0, tail_thrust = 0, stabilator = 0, torque = 0;
  double tail_torque = 0;  ///< N*m, tail-rotor shaft torque (Bailey)
  double coning = 0, flap_1c = 0, flap_1s = 0;
  double mean_inflow = 0;  ///< mean downward inflow through the disk per Omega R (incl. external flow in two-way)
  double lateral_accel_g = 0;  ///< lateral specific force fed to the stabilator schedule, g (HT's own side force left out)
  /// m, Earth frame (x North, y East, z down): the main-rotor hub, the point sent to the CFD
  /// as RotorLoads::hub_position (the CG plus the body-to-Earth rotation of the hub's offset).
  Vec3 main_hub_position = Vec3::Zero();
};

/// One rotor as the CFD sees it: Earth frame, SI, forces ON THE AIR.
/// segments_per_blade 0: sent as a disk of the given thrust.
struct RotorLoads {
  struct Segment {
    Vec3 position = Vec3::Zero();
    double span = 0, chord = 0;
    Vec3 force = Vec3::Zero();
  };
  std::string name;
  Vec3 hub_position = Vec3::Zero(), shaft_axis = Vec3::Zero();
  double rotor_speed = 0;     ///< rad/s
  int rotation_sense = 1;
  double azimuth_blade1 = 0;  ///< rad
  double radius = 0, thrust = 0;
  int blade_count = 0, segments_per_blade = 0;
  std::vector<Segment> segments;  ///< blade-major
};

class Aircraft {
 public:
  virtual ~Aircraft() = default;

  /// Where the rotor states sit in the state vector.
  virtual const StateLayout& layout() const = 0;
  /// x' for controls `u`; air velocities from `field` (nullptr: still air).
  virtual State derivative(double t, const State& x, const StickInputs& u, const AirVelocityField* field,
                           ModelOutputs* out = nullptr) const = 0;
  /// A state at rest in the given attitude with the blades at a nominal coning.
  virtual State initial_state(const Vec3& position, double roll, double pitch, double heading,
                              const Vec3& velocity_earth) const = 0;
  /// The controls the trim starts its Newton iteration from.
  virtual StickInputs trim_guess() const = 0;

  /// The points whose air velocity the model samples, Earth frame (the coupling's sample points).
  virtual void sample_points(const State& x, std::vector<Vec3>& points) const = 0;
  virtual int sample_point_count() const = 0;

  /// The rotors' loads of the derivative() call at x that filled `out`.
  virtual std::vector<RotorLoads> rotor_loads(const State& x, const ModelOutputs& out) const = 0;
  /// Main-rotor speed, rad/s (blade passage = 2 pi / (blades x speed)).
  virtual double rotor_speed() const = 0;

  virtual const ModelOptions& options() const = 0;
};

}  // namespace rotorship::flightsim
