#pragma once
// Deterministic random payloads of the realistic size (4 blades x 10 segments
// on the main rotor, a tail rotor sent as a disk, 20 body points), so that one
// side can regenerate and check every value the other sent. Used by
// rotorship-exchange-peer, the process tests and the benchmark.

#include <cstdint>
#include <string>

#include "coupling/protocol/messages.hpp"

namespace rotorship::protocol::payload {

inline constexpr int k_main_blades = 4;
inline constexpr int k_main_segments = 10;
inline constexpr int k_body_points = 20;
/// Sample points: the main-rotor segments at the next step, then the body points.
inline constexpr int k_sample_points = k_main_blades * k_main_segments + k_body_points;

/// The loads (or, for step -1, trim) message the flight-sim side sends at `step`.
LoadsMessage make_loads(std::uint64_t seed, std::int64_t step);

/// The velocities the CFD side answers at `step` (one per sample point).
VelocitiesMessage make_velocities(std::uint64_t seed, std::int64_t step);

/// "" if `got` equals make_loads(seed, step) bit for bit, else the first difference.
std::string compare_loads(const LoadsMessage& got, std::uint64_t seed, std::int64_t step);
std::string compare_velocities(const VelocitiesMessage& got, std::uint64_t seed, std::int64_t step);

}  // namespace rotorship::protocol::payload
