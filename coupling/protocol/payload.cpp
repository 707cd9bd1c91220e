#include "coupling/protocol/payload.hpp"

#include <cmath>
#include <cstring>
#include <numbers>

namespace rotorship::protocol::payload {
namespace {

// splitmix64 (Steele, Lea & Flood 2014): a counter-based generator, so every
// value is a pure function of (seed, step, stream, index).
std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

struct Stream {
  std::uint64_t state;
  Stream(std::uint64_t seed, std::int64_t step, std::uint64_t stream)
      : state(mix(seed ^ mix(static_cast<std::uint64_t>(step) ^ mix(stream)))) {}
  /// uniform in [lo, hi)
  double uniform(double lo, double hi) {
    state = mix(state);
    return lo + (hi - lo) * static_cast<double>(state >> 11) * 0x1.0p-53;
  }
  Vec3 vec(double lo, double hi) { return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)}; }
};

bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same(const Vec3& a, const Vec3& b) { return same(a[0], b[0]) && same(a[1], b[1]) && same(a[2], b[2]); }

}  // namespace

LoadsMessage make_loads(std::uint64_t seed, std::int64_t step) {
  Stream r(seed, step, 1);
  LoadsMessage m;
  m.step = step;
  m.time = 0.01 * static_cast<double>(step < 0 ? 0 : step);
  m.aircraft_position = {r.uniform(-50, 50), r.uniform(-50, 50), r.uniform(-40, -10)};
  m.aircraft_attitude = r.vec(-0.2, 0.2);
  RotorState main;
  main.name = "main";
  main.hub_position = {m.aircraft_position[0], m.aircraft_position[1], m.aircraft_position[2] - 1.8};
  main.shaft_axis = {r.uniform(-0.1, 0.1), r.uniform(-0.1, 0.1), -1.0};
  main.rotor_speed = 27.0;
  main.rotation_sense = 1;
  main.azimuth_blade1 = r.uniform(0, 2 * std::numbers::pi);
  main.radius = 8.18;
  main.thrust = r.uniform(70e3, 90e3);
  main.blade_count = k_main_blades;
  main.segments_per_blade = k_main_segments;
  for (int i = 0; i < k_main_blades * k_main_segments; ++i) {
    BladeSegmentLoad s;
    s.position = {r.uniform(-8.2, 8.2), r.uniform(-8.2, 8.2), r.uniform(-22, -20)};
    s.span = 0.75;
    s.chord = 0.53;
    s.force = {r.uniform(-300, 300), r.uniform(-300, 300), r.uniform(0, 3000)};
    main.segments.push_back(s);
  }
  RotorState tail;
  tail.name = "tail";
  tail.hub_position = {m.aircraft_position[0] - 9.9, m.aircraft_position[1], m.aircraft_position[2] - 1.0};
  tail.shaft_axis = {0.0, -1.0, 0.0};
  tail.rotor_speed = 124.6;
  tail.rotation_sense = -1;
  tail.azimuth_blade1 = r.uniform(0, 2 * std::numbers::pi);
  tail.radius = 1.68;
  tail.thrust = r.uniform(3e3, 6e3);
  tail.blade_count = 4;
  tail.segments_per_blade = 0;
  m.rotors = {main, tail};
  for (int i = 0; i < k_sample_points; ++i) m.sample_points.push_back(r.vec(-60, 60));
  return m;
}

VelocitiesMessage make_velocities(std::uint64_t seed, std::int64_t step) {
  Stream r(seed, step, 2);
  VelocitiesMessage v;
  v.step = step;
  v.time = 0.01 * static_cast<double>(step + 1);
  for (int i = 0; i < k_sample_points; ++i) v.velocity.push_back(r.vec(-30, 30));
  return v;
}

std::string compare_loads(const LoadsMessage& got, std::uint64_t seed, std::int64_t step) {
  const LoadsMessage want = make_loads(seed, step);
  const std::string at = "loads step " + std::to_string(step) + ": ";
  if (got.step != want.step) return at + "step " + std::to_string(got.step);
  if (!same(got.time, want.time)) return at + "time";
  if (!same(got.aircraft_position, want.aircraft_position)) return at + "aircraft_position";
  if (!same(got.aircraft_attitude, want.aircraft_attitude)) return at + "aircraft_attitude";
  if (got.rotors.size() != want.rotors.size()) return at + "rotor count";
  for (std::size_t i = 0; i < want.rotors.size(); ++i) {
    const RotorState& g = got.rotors[i];
    const RotorState& w = want.rotors[i];
    const std::string rotor = at + "rotor " + w.name + ": ";
    if (g.name != w.name) return rotor + "name " + g.name;
    if (!same(g.hub_position, w.hub_position) || !same(g.shaft_axis, w.shaft_axis)) return rotor + "hub/shaft";
    if (!same(g.rotor_speed, w.rotor_speed) || g.rotation_sense != w.rotation_sense) return rotor + "speed/sense";
    if (!same(g.azimuth_blade1, w.azimuth_blade1) || !same(g.radius, w.radius) || !same(g.thrust, w.thrust))
      return rotor + "azimuth/radius/thrust";
    if (g.blade_count != w.blade_count || g.segments_per_blade != w.segments_per_blade) return rotor + "counts";
    if (g.segments.size() != w.segments.size()) return rotor + "segment count";
    for (std::size_t s = 0; s < w.segments.size(); ++s)
      if (!same(g.segments[s].position, w.segments[s].position) || !same(g.segments[s].span, w.segments[s].span) ||
          !same(g.segments[s].chord, w.segments[s].chord) || !same(g.segments[s].force, w.segments[s].force))
        return rotor + "segment " + std::to_string(s);
  }
  if (got.sample_points.size() != want.sample_points.size()) return at + "sample point count";
  for (std::size_t i = 0; i < want.sample_points.size(); ++i)
    if (!same(got.sample_points[i], want.sample_points[i])) return at + "sample point " + std::to_string(i);
  return {};
}

std::string compare_velocities(const VelocitiesMessage& got, std::uint64_t seed, std::int64_t step) {
  const VelocitiesMessage want = make_velocities(seed, step);
  const std::string at = "velocities step " + std::to_string(step) + ": ";
  if (got.step != want.step) return at + "step " + std::to_string(got.step);
  if (!same(got.time, want.time)) return at + "time";
  if (got.velocity.size() != want.velocity.size()) return at + "count " + std::to_string(got.velocity.size());
  for (std::size_t i = 0; i < want.velocity.size(); ++i)
    if (!same(got.velocity[i], want.velocity[i])) return at + "velocity " + std::to_string(i);
  return {};
}

}  // namespace rotorship::protocol::payload
