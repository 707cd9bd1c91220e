#include "flightsim/model/uh60a_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "coupling/units/units.hpp"
#include "flightsim/airframe/tail_surface.hpp"
#include "flightsim/inflow/pitt_peters.hpp"
#include "flightsim/math/fast_atan2.hpp"

namespace rotorship::flightsim {

namespace {

/// Body offset from the CG of a station (FS aft, WL up, BL right; inches).
Vec3 station_offset(const std::array<double, 3>& st, const std::array<double, 2>& cg) {
  return Vec3(-(st[0] - cg[0]) * units::in, st[2] * units::in, -(st[1] - cg[1]) * units::in);
}

/// The state layout of the data's blade count (the state vector holds at most kMaxBlades).
StateLayout layout_of(const Uh60aData& data) {
  const int n = data.rotor.blade_count;
  if (n < 1 || n > kMaxBlades)
    throw std::invalid_argument("flight model: the state vector holds 1 to " + std::to_string(kMaxBlades) +
                                " blades; the aircraft data has " + std::to_string(n));
  return StateLayout{n};
}

/// The blades' flap and lag (rates too, or zero) from the state.
std::array<BladeState, kMaxBlades> blade_states(const StateLayout& L, const State& x, bool with_rates) {
  std::array<BladeState, kMaxBlades> b{};
  for (int k = 0; k < L.blade_count; ++k) {
    const int i = L.blade(k);
    b[static_cast<std::size_t>(k)] = {x[i], x[i + 1], with_rates ? x[i + 2] : 0.0, with_rates ? x[i + 3] : 0.0};
  }
  return b;
}

Eigen::Quaterniond quat(const State& x) {
  return Eigen::Quaterniond(x[idx::quaternion], x[idx::quaternion + 1], x[idx::quaternion + 2],
                            x[idx::quaternion + 3]);
}

}  // namespace

Uh60aModel::Uh60aModel(const Uh60aData& data, const AircraftConfig& config, ModelOptions options)
    : m_data(data), m_config(config), m_options(options), m_layout(layout_of(data)), m_rotor(data.rotor),
      m_tail(data.tail) {
  if (!(config.gross_mass > 0)) throw std::invalid_argument("flight model: gross mass must be > 0");
  if (!(config.density > 0)) throw std::invalid_argument("flight model: air density must be > 0");
  const double t = data.rotor.shaft_tilt_pitch, f = data.rotor.shaft_tilt_roll;
  m_body_to_shaft << std::cos(t), 0, -std::sin(t), std::sin(t) * std::sin(f), std::cos(f), std::cos(t) * std::sin(f),
      std::sin(t) * std::cos(f), -std::sin(f), std::cos(t) * std::cos(f);
  const auto& m = data.mass;
  m_inertia << m.ixx, 0, -m.ixz, 0, m.iyy, 0, -m.ixz, 0, m.izz;
  m_inertia_inv = m_inertia.inverse();
  const auto& cg = config.cg_station_in;
  m_hub = station_offset(data.rotor.hub_station, cg);
  m_tr = station_offset(data.tail.station, cg);
  m_fus = station_offset(data.fuselage.station, cg);
  m_ht = station_offset(data.horizontal_tail.station, cg);
  m_vt = station_offset(data.vertical_tail.station, cg);
  const int n = sample_point_count();
  m_points.resize(static_cast<std::size_t>(n));
  m_air.resize(static_cast<std::size_t>(n));
  m_air_shaft.resize(static_cast<std::size_t>(n - kBodyPoints));
}

void Uh60aModel::sample_points(const State& x, std::vector<Vec3>& points) const {
  const Mat3 Ceb = body_to_earth(x);
  const Vec3 r(x[idx::position], x[idx::position + 1], x[idx::position + 2]);
  const auto blades = blade_states(m_layout, x, false);
  m_rotor.segment_positions(x[m_layout.azimuth()], blades.data(), m_seg_local);
  const Mat3 Tsb = m_body_to_shaft.transpose();
  points.resize(static_cast<std::size_t>(sample_point_count()));
  std::size_t i = 0;
  for (const Vec3& s : m_seg_local) points[i++] = r + Ceb * (m_hub + Tsb * s);
  points[i++] = r + Ceb * m_fus;
  points[i++] = r + Ceb * m_tr;
  points[i++] = r + Ceb * m_ht;
  points[i++] = r + Ceb * m_vt;
}

State Uh60aModel::initial_state(const Vec3& position, double roll, double pitch, double heading,
                                const Vec3& velocity_earth) const {
  const StateLayout& L = m_layout;
  State x = State::Zero(L.count());
  x.segment<3>(idx::position) = position;
  x.segment<4>(idx::quaternion) = quaternion_from_euler(roll, pitch, heading);
  x.segment<3>(idx::velocity) = earth_to_body(roll, pitch, heading) * velocity_earth;
  for (int k = 0; k < L.blade_count; ++k) {
    x[L.blade(k)] = 3.0 * units::deg;
    x[L.blade(k) + 1] = -1.0 * units::deg;
  }
  x[L.inflow()] = m_options.pitt_peters ? 0.06 : 0.0;
  x[L.tail_inflow()] = 0.05;
  x[L.twist_load()] = m_config.gross_mass * m_config.gravity / L.blade_count;  // trimInit.jl: WEIGHT/NB
  return x;
}


/// One derivative() call's intermediate values, filled in the order of the
/// sections below (air, main rotor, interference, airframe, rates).
struct Uh60aModel::Evaluation {
  // body kinematics
  Eigen::Quaterniond q;
  Mat3 Ceb, Cbe;
  Vec3 v, w;
  Vec3 hub_earth = Vec3::Zero();  // the main-rotor hub, Earth frame
  int nseg = 0;
  bool rotor_flow_outside = false, pp_on = false, wash_on = false;
  // main rotor
  std::array<BladeState, kMaxBlades> blades{};
  PitchCommand pc;
  MainRotorInputs ri;
  Vec3 mean_air_s = Vec3::Zero();
  double tip = 0, mu_x = 0, mu_y = 0, mu_z = 0, lambda0 = 0;
  // interference
  Vec3 wash_fus = Vec3::Zero(), wash_tail = Vec3::Zero(), v_cg_rel = Vec3::Zero();
  double vxz = 0, eps = 0, sig = 0, sq_vt = 0, sq_ht = 0;
  // airframe
  AeroLoads mr, fus, trl, vt, ht;
  TailRotorOutputs to;
  double ay_g = 0, stab = 0;
  Vec3 F = Vec3::Zero(), M = Vec3::Zero();
};

State Uh60aModel::derivative(double t, const State& x, const StickInputs& u, const AirVelocityField* field,
                             ModelOutputs* out) const {
  Evaluation e;
  e.q = quat(x);
  e.Ceb = e.q.normalized().toRotationMatrix();
  e.Cbe = e.Ceb.transpose();
  e.v = Vec3(x[idx::velocity], x[idx::velocity + 1], x[idx::velocity + 2]);
  e.w = Vec3(x[idx::rate], x[idx::rate + 1], x[idx::rate + 2]);
  e.hub_earth = main_hub_earth(x, e.Ceb);
  e.nseg = m_rotor.blade_count() * m_rotor.segment_count();
  e.rotor_flow_outside = field && field->includes_rotor_induced_flow();
  e.pp_on = m_options.pitt_peters && !e.rotor_flow_outside;
  e.wash_on = m_options.rotor_wash && !e.rotor_flow_outside;

  sample_air(x, t, field, e);
  main_rotor(x, u, field, e);
  interference(e);
  airframe(x, u, e);
  const State xd = rates(x, e);
  if (out) fill_outputs(e, *out);
  return xd;
}

// --- air velocities at every sample point
void Uh60aModel::sample_air(const State& x, double t, const AirVelocityField* field, Evaluation& e) const {
  if (field) {
    sample_points(x, m_points);
    field->sample(m_points, t, m_air);
  } else {  // still air: only the body points are read below (the rotor gets no external velocities)
    for (int i = 0; i < kBodyPoints; ++i) m_air[static_cast<std::size_t>(e.nseg + i)].setZero();
  }
}

// --- main rotor, and the hub's motion relative to the (disk-mean) air
void Uh60aModel::main_rotor(const State& x, const StickInputs& u, const AirVelocityField* field,
                            Evaluation& e) const {
  const auto& d = m_data;
  const double rho = m_config.density, g = m_config.gravity;
  const Mat3& Tbs = m_body_to_shaft;
  const StateLayout& L = m_layout;
  e.blades = blade_states(L, x, true);
  e.pc = mix_controls(d.mixing, u);
  MainRotorInputs& ri = e.ri;
  ri.azimuth = x[L.azimuth()];
  ri.hub_velocity = Tbs * (e.v + e.w.cross(m_hub));
  ri.body_rate = Tbs * e.w;
  ri.gravity = Tbs * (e.Cbe * Vec3(0, 0, g));
  ri.hub_from_cg = Tbs * m_hub;
  ri.theta0 = e.pc.theta0;
  ri.theta1c = e.pc.theta1c;
  ri.theta1s = e.pc.theta1s;
  // GENHEL's dynamic twist (parameters.yaml dynamic_twist): tip twist = KVDT(Veq) x33,
  // KVDT = clamp(1.4e-4 - 4.4e-6 Veq_kt, -5.2e-4, -3.0e-4) deg/lb, x33 the filtered mean blade load
  const double veq_twist_kt = e.v.norm() * units::per_kt * std::sqrt(rho / 1.225);
  const double kvdt_deg_per_lb = std::clamp(1.4e-4 - 4.4e-6 * veq_twist_kt, -5.2e-4, -3.0e-4);
  ri.dynamic_twist_tip = kvdt_deg_per_lb * (x[L.twist_load()] / units::lbf) * units::deg;
  ri.lambda0 = e.pp_on ? x[L.inflow()] : 0.0;
  ri.lambda1s = e.pp_on ? x[L.inflow() + 1] : 0.0;
  ri.lambda1c = e.pp_on ? x[L.inflow() + 2] : 0.0;
  ri.blades = e.blades.data();
  if (field) {
    const Mat3 Tse = Tbs * e.Cbe;
    for (int i = 0; i < e.nseg; ++i) {
      m_air_shaft[static_cast<std::size_t>(i)] = Tse * m_air[static_cast<std::size_t>(i)];
      e.mean_air_s += m_air_shaft[static_cast<std::size_t>(i)];
    }
    e.mean_air_s /= e.nseg;
    ri.external_air_velocity = m_air_shaft.data();
  }
  ri.density = rho;
  ri.speed_of_sound = m_config.speed_of_sound;
  ri.yawed_flow = m_options.yawed_flow;
  m_rotor.evaluate(ri, m_rotor_out);
  e.tip = d.rotor.omega * d.rotor.radius;

  // hub motion relative to the (disk-mean) air, shaft axes
  const Vec3 hub_rel = ri.hub_velocity - e.mean_air_s;
  e.mu_x = hub_rel.x() / e.tip;
  e.mu_y = hub_rel.y() / e.tip;
  e.mu_z = -hub_rel.z() / e.tip;
  e.lambda0 = e.pp_on ? x[L.inflow()] : 0.0;
}

// --- interference: wash factors (tables.md, "Rotor-wash interaction"), down- and sidewash at the tails
void Uh60aModel::interference(Evaluation& e) const {
  const auto& d = m_data;
  const MainRotorOutputs& ro = m_rotor_out;
  const double chi_deg =
      fast_atan2(std::sqrt(e.mu_x * e.mu_x + e.mu_y * e.mu_y), std::abs(e.lambda0 + e.mu_z)) * units::per_deg;
  const double a1f_deg = -ro.flap_1c * units::per_deg;
  const double chi_arg = std::clamp(chi_deg + a1f_deg, 0.0, 100.0), a1f_arg = std::clamp(a1f_deg, -6.0, 6.0);
  const double wash = e.wash_on ? e.lambda0 * e.tip : 0.0;
  e.wash_fus = e.wash_on ? Vec3(d.interference.kx_fuselage(chi_arg, a1f_arg) * wash, 0,
                                -d.interference.kz_fuselage(chi_arg, a1f_arg) * wash)
                         : Vec3::Zero();
  e.wash_tail = e.wash_on ? Vec3(d.interference.kx_tail(chi_arg, a1f_arg) * wash, 0,
                                 -d.interference.kz_tail(chi_arg, a1f_arg) * wash)
                          : Vec3::Zero();

  e.v_cg_rel = relative_velocity(e, m_fus, 0);
  const Vec3& v_cg_rel = e.v_cg_rel;
  e.vxz = std::sqrt(v_cg_rel.x() * v_cg_rel.x() + v_cg_rel.z() * v_cg_rel.z());
  const double alpha_deg = fast_atan2(v_cg_rel.z(), std::abs(v_cg_rel.x())) * units::per_deg;
  const double psi_deg = -fast_atan2(v_cg_rel.y(), e.vxz) * units::per_deg;
  e.eps = d.interference.downwash(alpha_deg) * units::deg;
  e.sig = d.interference.sidewash(psi_deg) * units::deg;
  e.sq_vt = std::sqrt(d.interference.vt_q_ratio(psi_deg));
  e.sq_ht = std::sqrt(d.interference.ht_q_ratio(alpha_deg));
}

/// Velocity of body point r_b (sample point `point` after the segments) relative to the air, body axes.
Vec3 Uh60aModel::relative_velocity(const Evaluation& e, const Vec3& r_b, int point) const {
  return Vec3(e.v + e.w.cross(r_b) - e.Cbe * m_air[static_cast<std::size_t>(e.nseg + point)]);
}

// --- airframe: fuselage, tail rotor, fin, stabilator; the total force and moment about the CG
void Uh60aModel::airframe(const State& x, const StickInputs& u, Evaluation& e) const {
  const auto& d = m_data;
  const double rho = m_config.density, g = m_config.gravity;
  const MainRotorOutputs& ro = m_rotor_out;
  const Mat3 Tsb = m_body_to_shaft.transpose();

  // fuselage
  const AeroLoads fus_local = fuselage_loads(d.fuselage, e.v_cg_rel + e.wash_fus, rho);
  e.fus = AeroLoads{fus_local.force, fus_local.moment + m_fus.cross(fus_local.force)};

  // tail rotor. Two-way: the CFD's tail disk pushes the air along -thrust axis,
  // so the sampled air velocity carries -lambda_i Omega R axis and the hub's
  // velocity relative to the air +lambda_i Omega R axis, i.e. mu_z gains the
  // inflow that Bailey's own state lambda_i adds again: remove it (subtract).
  // This assumes the CFD resolves the tail disk's momentum-theory inflow; on a
  // mesh that does not, the tail sees less inflow than it should (the CFD's
  // warning about empty load bins says so).
  const double tip_tr = d.tail.omega * d.tail.radius;
  Vec3 v_tr = relative_velocity(e, m_tr, 1);
  if (e.rotor_flow_outside) v_tr -= x[m_layout.tail_inflow()] * tip_tr * m_tail.thrust_axis();
  v_tr = Vec3(v_tr.x() * e.sq_vt, (v_tr.y() - v_tr.x() * e.sig) * e.sq_vt, (v_tr.z() - v_tr.x() * e.eps) * e.sq_vt) +
         e.wash_fus;
  TailRotorInputs ti;
  ti.air_relative_velocity = v_tr;
  ti.pitch_command = e.pc.tail_rotor;
  ti.inflow = x[m_layout.tail_inflow()];
  ti.density = rho;
  ti.flight_speed_xz = e.vxz;
  e.to = m_tail.evaluate(ti);
  e.trl = AeroLoads{e.to.force, e.to.moment_hub + m_tr.cross(e.to.force)};

  // fin, then the stabilator
  Vec3 v_vt = relative_velocity(e, m_vt, 3);
  v_vt = Vec3(v_vt.x() * e.sq_vt, v_vt.y() - v_vt.x() * e.sig, v_vt.z() * e.sq_vt) + e.wash_tail;
  const AeroLoads vt_local = tail_surface_loads(d.vertical_tail, SurfaceKind::vertical, v_vt, 0.0, rho);
  e.vt = AeroLoads{vt_local.force, m_vt.cross(vt_local.force)};
  e.mr = AeroLoads{Tsb * ro.force, Tsb * ro.moment};

  // Stabilator schedule with its lateral-acceleration term. GENHEL's ay is the body
  // lateral specific force (v' - g sin(phi) cos(theta) + r u - p w)/g = F_y/(m g)
  // (stabSched.jl; GenHel.jl builds it from u', caveat 2 of the data README, v' used here).
  // It is taken from this evaluation's forces without the stabilator's own side force
  // (zero at zero sideslip, and it would make the schedule implicit).
  e.ay_g = (e.mr.force.y() + e.trl.force.y() + e.fus.force.y() + e.vt.force.y()) / (m_config.gross_mass * g);
  const double veq_kt = e.v_cg_rel.norm() * units::per_kt * std::sqrt(rho / 1.225);
  e.stab = stabilator_schedule(veq_kt, collective_percent(d.mixing, u), e.w.y(), e.ay_g);
  Vec3 v_ht = relative_velocity(e, m_ht, 2);
  v_ht = Vec3(v_ht.x() * e.sq_ht, v_ht.y(), (v_ht.z() - v_ht.x() * e.eps) * e.sq_ht) + e.wash_tail;
  const AeroLoads ht_local = tail_surface_loads(d.horizontal_tail, SurfaceKind::horizontal, v_ht, e.stab, rho);
  e.ht = AeroLoads{ht_local.force, m_ht.cross(ht_local.force)};

  e.F = e.mr.force + e.trl.force + e.fus.force + e.ht.force + e.vt.force;
  e.M = e.mr.moment + e.trl.moment + e.fus.moment + e.ht.moment + e.vt.moment;
}

// --- rigid body, blades, inflow states
State Uh60aModel::rates(const State& x, const Evaluation& e) const {
  const auto& d = m_data;
  const StateLayout& L = m_layout;
  const MainRotorOutputs& ro = m_rotor_out;
  const Vec3 &v = e.v, &w = e.w;
  State xd = State::Zero(L.count());
  xd.segment<3>(idx::position) = e.Ceb * v;
  const Eigen::Quaterniond qw(0, w.x(), w.y(), w.z());
  const Eigen::Quaterniond qd = e.q * qw;
  xd[idx::quaternion] = 0.5 * qd.w();
  xd[idx::quaternion + 1] = 0.5 * qd.x();
  xd[idx::quaternion + 2] = 0.5 * qd.y();
  xd[idx::quaternion + 3] = 0.5 * qd.z();
  xd.segment<3>(idx::velocity) = e.F / m_config.gross_mass + e.Cbe * Vec3(0, 0, m_config.gravity) - w.cross(v);
  xd.segment<3>(idx::rate) = m_inertia_inv * (e.M - w.cross(m_inertia * w));
  for (int k = 0; k < L.blade_count; ++k) {
    const BladeState& r = ro.blade_rates[static_cast<std::size_t>(k)];
    xd[L.blade(k)] = r.flap;
    xd[L.blade(k) + 1] = r.lag;
    xd[L.blade(k) + 2] = r.flap_rate;
    xd[L.blade(k) + 3] = r.lag_rate;
  }
  xd[L.azimuth()] = d.rotor.omega;
  if (e.pp_on) {
    PittPetersInputs pi;
    pi.lambda = {x[L.inflow()], x[L.inflow() + 1], x[L.inflow() + 2]};
    pi.mu_x = e.mu_x;
    pi.mu_y = e.mu_y;
    pi.mu_z = e.mu_z;
    pi.ct = ro.ct;
    pi.c1s = ro.c1s;
    pi.c1c = ro.c1c;
    pi.omega = d.rotor.omega;
    if (m_options.ground_effect) {
      const double height = std::max(m_options.ground_z - e.hub_earth.z(), 0.5 * d.rotor.radius);
      const double ratio = d.rotor.radius / (4.0 * height);
      pi.ground_factor = 1.0 - ratio * ratio;
    }
    const auto lr = pitt_peters_rates(pi);
    for (int i = 0; i < 3; ++i) xd[L.inflow() + i] = lr[static_cast<std::size_t>(i)];
  }
  xd[L.tail_inflow()] = e.to.inflow_rate;
  xd[L.twist_load()] = (ro.mean_blade_load - x[L.twist_load()]) / d.rotor.twist_time_constant;
  return xd;
}

void Uh60aModel::fill_outputs(const Evaluation& e, ModelOutputs& out) const {
  const MainRotorOutputs& ro = m_rotor_out;
  out.main_rotor = e.mr;
  out.tail_rotor = e.trl;
  out.fuselage = e.fus;
  out.horizontal_tail = e.ht;
  out.vertical_tail = e.vt;
  out.force = e.F;
  out.moment = e.M;
  out.thrust = ro.thrust;
  out.ct = ro.ct;
  out.tail_thrust = e.to.thrust;
  out.tail_torque = e.to.torque;
  out.stabilator = e.stab;
  out.torque = ro.aero_torque;
  out.coning = ro.coning;
  out.flap_1c = ro.flap_1c;
  out.flap_1s = ro.flap_1s;
  out.mean_inflow = e.lambda0 + e.mu_z;
  out.lateral_accel_g = e.ay_g;
  out.main_hub_position = e.hub_earth;
}

Vec3 Uh60aModel::main_hub_earth(const State& x, const Mat3& Ceb) const {
  return Vec3(x[idx::position], x[idx::position + 1], x[idx::position + 2]) + Ceb * m_hub;
}

std::vector<RotorLoads> Uh60aModel::rotor_loads(const State& x, const ModelOutputs& out) const {
  const MainRotorOutputs& ro = m_rotor_out;
  const auto& d = m_data;
  const Mat3 Ceb = body_to_earth(x);
  const Mat3 Ces = Ceb * m_body_to_shaft.transpose();
  const Vec3 r(x[idx::position], x[idx::position + 1], x[idx::position + 2]);
  RotorLoads main;
  main.name = "main";
  main.hub_position = main_hub_earth(x, Ceb);
  main.shaft_axis = Ces * Vec3(0, 0, -1);
  main.rotor_speed = d.rotor.omega;
  main.rotation_sense = 1;
  main.azimuth_blade1 = x[m_layout.azimuth()];
  main.radius = d.rotor.radius;
  main.thrust = out.thrust;
  main.blade_count = m_rotor.blade_count();
  main.segments_per_blade = m_rotor.segment_count();
  for (int k = 0; k < main.blade_count; ++k)
    for (int j = 0; j < main.segments_per_blade; ++j) {
      const std::size_t i = static_cast<std::size_t>(k * main.segments_per_blade + j);
      RotorLoads::Segment s;
      s.position = main.hub_position + Ces * ro.segment_position[i];
      s.span = d.rotor.segment_width[static_cast<std::size_t>(j)];
      s.chord = d.rotor.chord;
      s.force = -(Ces * ro.segment_force[i]);  // on the air
      main.segments.push_back(s);
    }
  RotorLoads tail;
  tail.name = "tail";
  tail.hub_position = r + Ceb * m_tr;
  tail.shaft_axis = Ceb * m_tail.thrust_axis();
  tail.rotor_speed = d.tail.omega;
  tail.rotation_sense = 1;  // sent as a disk: the sense does not enter its source
  tail.radius = d.tail.radius;
  tail.thrust = out.tail_thrust;
  tail.blade_count = d.tail.blade_count;
  tail.segments_per_blade = 0;
  return {main, tail};
}

}  // namespace rotorship::flightsim
