#include "case_setup.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "coupling/wind/wind_keys.hpp"


namespace rotorship::cfd::app {

CaseSetup read_case_setup(const casefile::CaseFile& c) {
  CaseSetup s;
  s.name = c.text("case.name");
  s.density = c.quantity("atmosphere.density");
  s.pressure = c.quantity("atmosphere.pressure");
  s.params.gas.gamma = c.quantity("atmosphere.gamma");
  s.wind = wind::read_wind_profile(c);  // generated domains stand on the ground plane z = 0 (cfd/mesh)

  const double a = std::sqrt(s.params.gas.gamma * s.pressure / s.density);
  s.params.fixed_dt = c.has("cfd.time_step") ? c.quantity("cfd.time_step") : 0.0;
  s.params.cfl = c.quantity("cfd.cfl");
  s.end_time = c.has("cfd.end_time") ? c.quantity("cfd.end_time") : c.quantity("coupling.duration");
  s.params.second_order = c.integer("cfd.scheme.order") == 2;
  s.params.limiter = c.boolean("cfd.scheme.limiter");
  s.params.time_integrator = c.text("cfd.scheme.time_integrator") == "ssp-rk4-3" ? time::TimeIntegrator::ssp_rk4_3
                                                                               : time::TimeIntegrator::ssp_rk3;
  s.params.venkat_k = c.quantity("cfd.scheme.limiter_k");
  s.params.flux.mach_cutoff =
      c.has("cfd.scheme.mach_cutoff") ? c.quantity("cfd.scheme.mach_cutoff") : std::max(0.01, s.wind.speed / a);
  // Limiter scales of a low-Mach flow: velocity U, pressure rho U^2, density rho U^2 / a^2.
  const double u_scale = std::max(s.wind.speed, 0.01 * a);
  s.params.reference = {s.density * u_scale * u_scale / (a * a), u_scale, u_scale, u_scale,
                        s.density * u_scale * u_scale};

  s.boundaries = bc::read_boundary_specs(c, s.pressure);

  OutputSettings& o = s.output;
  o.progress_every = static_cast<int>(c.integer("cfd.output.progress_every"));
  o.snapshot_interval = c.quantity("cfd.output.snapshot_interval");
  o.slice_interval = c.quantity("cfd.output.slice_interval");
  o.probe_interval = c.quantity("cfd.output.probe_interval");
  o.checkpoint_interval = c.quantity("cfd.output.checkpoint_interval");
  if (c.has("cfd.output.slices"))
    for (const auto& it : c.items("cfd.output.slices")) {
      io::PlaneSlice sl;
      sl.name = it.text("name");
      sl.origin = it.vector3("origin");
      sl.u_axis = it.vector3("u_axis");
      sl.v_axis = it.vector3("v_axis");
      sl.nu = static_cast<int>(it.integer("nu"));
      sl.nv = static_cast<int>(it.integer("nv"));
      o.slices.push_back(sl);
    }
  if (c.has("cfd.output.probes"))
    for (const auto& it : c.items("cfd.output.probes")) o.probes.push_back({it.text("name"), it.vector3("position")});

  if (c.has("cfd.airwake_database")) {
    AirwakeLattice l;
    l.lower = c.vector3("cfd.airwake_database.lower");
    l.upper = c.vector3("cfd.airwake_database.upper");
    l.nx = static_cast<int>(c.integer("cfd.airwake_database.nx"));
    l.ny = static_cast<int>(c.integer("cfd.airwake_database.ny"));
    l.nz = static_cast<int>(c.integer("cfd.airwake_database.nz"));
    l.interval = c.quantity("cfd.airwake_database.interval");
    l.file = c.text("cfd.airwake_database.file");
    if (c.boolean("cfd.airwake_database.after_trim")) {
      l.start = c.quantity("coupling.trim_time");
      const double frames = l.start / l.interval;
      if (std::abs(frames - std::round(frames)) > 1e-6)
        throw std::runtime_error(c.where("coupling.trim_time") + ": cfd.airwake_database.after_trim needs trim_time a "
                                 "multiple of cfd.airwake_database.interval (the first frame lands on it)");
      if (!c.has("cfd.end_time")) s.end_time = l.start + c.quantity("coupling.duration");
    }
    s.airwake = l;
  }
  return s;
}

std::vector<std::unique_ptr<bc::BoundaryCondition>> make_boundaries(const CaseSetup& s,
                                                                    const bc::BoundaryRegistry& registry) {
  const bc::FreeStream free_stream{s.density, s.pressure, s.wind};
  std::vector<std::unique_ptr<bc::BoundaryCondition>> out;
  for (const bc::BoundarySpec& b : s.boundaries) out.push_back(registry.make(b.type, {b, s.params.gas, free_stream}));
  return out;
}

}  // namespace rotorship::cfd::app
