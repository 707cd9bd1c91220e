#include "flightsim/io/loads_message.hpp"

#include <stdexcept>

namespace rotorship::flightsim {

namespace {
protocol::Vec3 pv(const Vec3& v) { return {v.x(), v.y(), v.z()}; }


protocol::RotorState to_message(const RotorLoads& r) {
  protocol::RotorState m;
  m.name = r.name;
  m.hub_position = pv(r.hub_position);
  m.shaft_axis = pv(r.shaft_axis);
  m.rotor_speed = r.rotor_speed;
  m.rotation_sense = r.rotation_sense;
  m.azimuth_blade1 = r.azimuth_blade1;
  m.radius = r.radius;
  m.thrust = r.thrust;
  m.blade_count = r.blade_count;
  m.segments_per_blade = r.segments_per_blade;
  for (const RotorLoads::Segment& s : r.segments) {
    protocol::BladeSegmentLoad l;
    l.position = pv(s.position);
    l.span = s.span;
    l.chord = s.chord;
    l.force = pv(s.force);
    m.segments.push_back(l);
  }
  return m;
}

}  // namespace

protocol::LoadsMessage make_loads_message(const Aircraft& aircraft, const State& x, const StickInputs& u,
                                          const AirVelocityField* field, double time, std::int64_t step, double dt) {
  ModelOutputs out;
  aircraft.derivative(time, x, u, field, &out);
  const Mat3 Ceb = body_to_earth(x);
  const Vec3 r(x[idx::position], x[idx::position + 1], x[idx::position + 2]);
  protocol::LoadsMessage m;
  m.time = time;
  m.step = step;
  m.aircraft_position = pv(r);
  m.aircraft_attitude = pv(euler_angles(x));
  for (const RotorLoads& rotor : aircraft.rotor_loads(x, out)) m.rotors.push_back(to_message(rotor));
  // where the velocities are wanted: one step ahead
  State ahead = x;
  ahead[aircraft.layout().azimuth()] += aircraft.rotor_speed() * dt;
  ahead.segment<3>(idx::position) += dt * (Ceb * Vec3(x.segment<3>(idx::velocity)));
  std::vector<Vec3> pts;
  aircraft.sample_points(ahead, pts);
  for (const Vec3& p : pts) m.sample_points.push_back(pv(p));
  return m;
}

std::vector<Vec3> to_vectors(const protocol::VelocitiesMessage& v) {
  std::vector<Vec3> out;
  out.reserve(v.velocity.size());
  for (const auto& a : v.velocity) out.emplace_back(a[0], a[1], a[2]);
  return out;
}

}  // namespace rotorship::flightsim
