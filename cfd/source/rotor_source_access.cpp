// rotor_loads() and apply_rotor_states(): the parts of rotor_sources.hpp that
// need no case file.
#include <stdexcept>

#include <fmt/format.h>

#include "cfd/source/actuator_disk.hpp"
#include "cfd/source/blade_segment_source.hpp"
#include "cfd/source/rotor_sources.hpp"

namespace rotorship::cfd::source {

const RotorLoads* rotor_loads(const MomentumSource& source) {
  if (const auto* d = dynamic_cast<const ActuatorDiskSource*>(&source)) return &d->loads();
  if (const auto* b = dynamic_cast<const BladeSegmentSource*>(&source)) return &b->loads();
  return nullptr;
}

std::string format_radial_csv(const MomentumSource& source) {
  const auto* d = dynamic_cast<const ActuatorDiskSource*>(&source);
  if (!d) return {};
  std::string csv = fmt::format("# rotor {} at t = {:.6g} s; inflow against the thrust, Gaussian-averaged at the disk\n"
                                "r_inner_m,r_outer_m,inflow_m_per_s,thrust_per_span_N_per_m\n",
                                d->name(), d->loads().time);
  for (const DiskAnnulus& a : d->annuli())
    csv += fmt::format("{:.6g},{:.6g},{:.6g},{:.6g}\n", a.r_inner, a.r_outer, a.inflow, a.thrust_per_span);
  return csv;
}

void apply_rotor_states(std::span<const std::unique_ptr<MomentumSource>> sources,
                        const std::vector<protocol::RotorState>& states, double time) {
  for (const protocol::RotorState& state : states) {
    CoupledRotorSource* target = nullptr;
    std::string names;
    for (const auto& s : sources) {
      auto* c = dynamic_cast<CoupledRotorSource*>(s.get());
      if (!c) continue;
      names += (names.empty() ? "" : ", ") + s->name();
      if (s->name() == state.name) target = c;
    }
    if (!target)
      throw std::runtime_error(fmt::format(
          "rotor state '{}' from the flight simulation has no coupled rotor source of that name in cfd.rotors[] "
          "(coupled sources: {})",
          state.name, names.empty() ? "none" : names));
    target->set_loads(state, time);
  }
}

}  // namespace rotorship::cfd::source
