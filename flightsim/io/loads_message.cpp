#include "flightsim/io/loads_message.hpp"

#include <stdexcept>

namespace rotorship::flightsim {

namespace {
protocol::Vec3 pv(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
}  // namespace

protocol::LoadsMessage make_loads_message(const Uh60aModel& model, const State& x, const StickInputs& u,
                                          const AirVelocityField* field, double time, std::int64_t step, double dt) {
  ModelOutputs out;
  model.derivative(time, x, u, field, &out);
  const MainRotorOutputs& ro = model.last_rotor_outputs();
  const auto& d = model.data();
  const Mat3 Ceb = body_to_earth(x);
  const Mat3 Ces = Ceb * model.body_to_shaft().transpose();
  const Vec3 r(x[idx::position], x[idx::position + 1], x[idx::position + 2]);
  protocol::LoadsMessage m;
  m.time = time;
  m.step = step;
  m.aircraft_position = pv(r);
  m.aircraft_attitude = pv(euler_angles(x));
  protocol::RotorState main;
  main.name = "main";
  const Vec3 hub = r + Ceb * model.hub_from_cg();
  main.hub_position = pv(hub);
  main.shaft_axis = pv(Ces * Vec3(0, 0, -1));
  main.rotor_speed = d.rotor.omega;
  main.rotation_sense = 1;
  main.azimuth_blade1 = x[idx::azimuth];
  main.radius = d.rotor.radius;
  main.thrust = out.thrust;
  main.blade_count = model.rotor().blade_count();
  main.segments_per_blade = model.rotor().segment_count();
  for (int k = 0; k < main.blade_count; ++k)
    for (int j = 0; j < main.segments_per_blade; ++j) {
      const std::size_t i = static_cast<std::size_t>(k * main.segments_per_blade + j);
      protocol::BladeSegmentLoad s;
      s.position = pv(hub + Ces * ro.segment_position[i]);
      s.span = d.rotor.segment_width[static_cast<std::size_t>(j)];
      s.chord = d.rotor.chord;
      s.force = pv(-(Ces * ro.segment_force[i]));  // on the air
      main.segments.push_back(s);
    }
  protocol::RotorState tail;
  tail.name = "tail";
  tail.hub_position = pv(r + Ceb * model.tail_rotor_from_cg());
  tail.shaft_axis = pv(Ceb * model.tail_rotor().thrust_axis());
  tail.rotor_speed = d.tail.omega;
  tail.rotation_sense = 1;  // sent as a disk: the sense does not enter its source
  tail.radius = d.tail.radius;
  tail.thrust = out.tail_thrust;
  tail.blade_count = d.tail.blade_count;
  tail.segments_per_blade = 0;
  m.rotors = {main, tail};
  // where the velocities are wanted: one step ahead
  State ahead = x;
  ahead[idx::azimuth] += d.rotor.omega * dt;
  ahead.segment<3>(idx::position) += dt * (Ceb * Vec3(x.segment<3>(idx::velocity)));
  std::vector<Vec3> pts;
  model.sample_points(ahead, pts);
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
