#pragma once
// The rotor momentum sources of rotorship-cfd, built from a case file:
// `cfd.rotors[]` declares any number of rotors, each an actuator disk (paper
// eq. 5; loads by blade-element theory from the local CFD velocity, or a
// prescribed / flight-simulation thrust as for the tail rotor) or a set of
// blade segments (paper eq. 6; loads from the flight simulation).
//
//   Schema s; declare_common_keys(s); declare_rotor_source_keys(s); ...
//   auto sources = make_rotor_sources(CaseFile::load(path, s));
//   each exchange:  apply_rotor_states(sources, loads_message.rotors, time);
//   each RK stage:  for (auto& s : sources) { s->update(t); s->add_force_density(cells, f); }
//   each step:      if (auto* l = rotor_loads(*s)) log(format_loads(s->name(), *l));

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "cfd/source/momentum_source.hpp"
#include "cfd/source/rotor_loads.hpp"
#include "cfd/source/rotor_params.hpp"
#include "coupling/protocol/messages.hpp"

namespace rotorship::casefile {
class Schema;
class CaseFile;
}  // namespace rotorship::casefile

namespace rotorship::cfd::source {

/// A source whose loads come from the flight simulation (blade segments, or a
/// disk with flight-simulation thrust).
class CoupledRotorSource {
 public:
  virtual ~CoupledRotorSource() = default;
  /// Loads valid at simulated time t (s), the start of the coupling step.
  virtual void set_loads(const protocol::RotorState& state, double time) = 0;
};

/// Declares the keys under cfd.rotors[] (name, model, loading, hub_position,
/// hub_velocity, shaft_axis, azimuth_reference, rotation_sense, radius,
/// root_cutout, blades, chord, twist, rotor_speed, collective, cyclic_cos,
/// cyclic_sin, lift_slope, zero_lift_angle, drag0, drag2, stall_angle,
/// tip_loss, gaussian_width, radial_stations, azimuth_stations, thrust,
/// kernel_cutoff). Reads atmosphere.density (a common key) for CT.
void declare_rotor_source_keys(casefile::Schema& schema);

/// One source per cfd.rotors[] item, in file order. Throws with the file
/// position, key and value for inconsistent items (e.g. root_cutout >= radius).
/// `warn` receives the sources' warnings (coarse mesh against a kernel); pass
/// one that prints on rank 0 only. Empty: every rank warns through spdlog.
std::vector<std::unique_ptr<MomentumSource>> make_rotor_sources(const casefile::CaseFile& case_file,
                                                                WarningSink warn = {});

/// The loads a rotor source computed at its last add_force_density (nullptr
/// for a source that is not a rotor).
const RotorLoads* rotor_loads(const MomentumSource& source);

/// The radial distribution of an actuator disk as CSV (header + one line per
/// annulus: r_inner_m, r_outer_m, inflow_m_per_s, thrust_per_span_N_per_m),
/// or "" for a source that is not an actuator disk.
std::string format_radial_csv(const MomentumSource& source);

/// Hands each RotorState to the coupled source of the same name; throws if a
/// state names no coupled source.
void apply_rotor_states(std::span<const std::unique_ptr<MomentumSource>> sources,
                        const std::vector<protocol::RotorState>& states, double time);

}  // namespace rotorship::cfd::source
