#pragma once
// The data the two programs exchange, as typed structs. SI units, Earth frame
// (x North, y East, z down) unless a field says otherwise. The file format that
// carries them is in coupling/PROTOCOL.md.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace rotorship::protocol {

using Vec3 = std::array<double, 3>;

/// One blade segment's load, as the flight simulation computed it.
struct BladeSegmentLoad {
  Vec3 position{};    ///< segment centre, Earth frame, m
  double span = 0.0;  ///< segment span length, m
  double chord = 0.0; ///< segment chord, m (sets the Gaussian kernel width, paper eq. 6)
  Vec3 force{};       ///< aerodynamic force ON THE AIR by the segment, Earth frame, N
};

/// One rotor (main or tail) at one instant.
struct RotorState {
  std::string name;          ///< "main" or "tail"
  Vec3 hub_position{};       ///< Earth frame, m
  Vec3 shaft_axis{};         ///< unit vector along the shaft, pointing in the thrust direction, Earth frame
  double rotor_speed = 0.0;  ///< Omega, rad/s (sign: positive for the rotor's own sense of rotation)
  int rotation_sense = 1;    ///< +1 anticlockwise seen from the thrust side (UH-60A main rotor, seen from above), -1 otherwise
  double azimuth_blade1 = 0.0;  ///< rad, from the tail (psi = 0 aft), in the rotor's sense of rotation
  double radius = 0.0;       ///< m
  double thrust = 0.0;       ///< total thrust along shaft_axis, N (the tail rotor's actuator disk uses this)
  int blade_count = 0;
  int segments_per_blade = 0;
  /// blade-major: segments[b * segments_per_blade + s]; empty for a rotor sent as a disk.
  std::vector<BladeSegmentLoad> segments;
};

/// trim.dat (flag 2) and loads.dat (flag 1): flight simulation -> CFD.
struct LoadsMessage {
  double time = 0.0;           ///< simulated time at the start of the step, s
  std::int64_t step = 0;       ///< coupling step n (the trim message uses step = -1)
  Vec3 aircraft_position{};    ///< centre of gravity, Earth frame, m
  Vec3 aircraft_attitude{};    ///< roll phi, pitch theta, heading psi (3-2-1 Euler), rad
  std::vector<RotorState> rotors;  ///< main first, then tail
  /// Points where velocities are wanted back (blade segments at the next step,
  /// then body points), Earth frame, m.
  std::vector<Vec3> sample_points;
};

/// velocities.dat (flag 1): CFD -> flight simulation.
struct VelocitiesMessage {
  double time = 0.0;          ///< simulated time the velocities belong to, s
  std::int64_t step = 0;      ///< coupling step n they answer
  std::vector<Vec3> velocity; ///< air velocity at each requested point, Earth frame, m/s, in request order
};

}  // namespace rotorship::protocol
