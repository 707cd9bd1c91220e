#include "cfd_keys.hpp"

#include "cfd/mesh/mesh_keys.hpp"
#include "cfd/source/rotor_sources.hpp"
#include "coupling/case/common_keys.hpp"

namespace rotorship::cfd::app {

using casefile::Dimension;

Registries builtin_registries() {
  Registries r;
  bc::register_builtin_boundary_conditions(r.boundaries);
  source::register_builtin_rotor_sources(r.rotors);
  return r;
}

void declare_cfd_keys(casefile::Schema& s) { declare_cfd_keys(s, builtin_registries()); }

void declare_cfd_keys(casefile::Schema& s, const Registries& registries) {
  s.quantity("cfd.time_step", Dimension::time, "fixed time step (the paper: 0.1 ms); absent: from cfd.cfl").positive();
  s.quantity("cfd.cfl", Dimension::dimensionless,
             "CFL number dt max(sum_f s_f A_f / 2V) when cfd.time_step is absent (1 = h/(3(|u|+a)) on a cube)")
      .defaults("0.8")
      .positive();
  s.quantity("cfd.end_time", Dimension::time, "simulated time to reach (default: coupling.duration)").positive();
  s.integer("cfd.scheme.order", "spatial order: 1 (first) or 2 (least-squares gradients)").defaults("2").at_least(1).at_most(2);
  s.choice("cfd.scheme.time_integrator", {"ssp-rk3", "ssp-rk4-3"},
           "explicit SSP Runge-Kutta (cfd/time/ssp_rk_scheme.hpp): ssp-rk3 (three stages, SSP coefficient 1) or "
           "ssp-rk4-3 (four stages, third order, SSP coefficient 2: stable to about twice the CFL number, "
           "2/3 of the work per simulated second)")
      .defaults("ssp-rk3");
  s.boolean("cfd.scheme.limiter", "Venkatakrishnan limiter of the gradients (switch off for smooth flows)").defaults("true");
  s.quantity("cfd.scheme.limiter_k", Dimension::dimensionless,
             "Venkatakrishnan K: eps^2 = K^3 V_c / L^3 ref^2, L = (domain volume)^(1/3), ref = (rho U^2/a^2, U, rho U^2), "
             "U = max(wind.speed, 0.01 a)")
      .defaults("5")
      .positive();
  s.quantity("cfd.scheme.mach_cutoff", Dimension::dimensionless,
             "AUSM+-up cut-off Mach number M_co (default: wind.speed / sound speed, at least 0.01)")
      .positive()
      .at_most(1.0);

  bc::declare_boundary_keys(s, registries.boundaries);

  s.integer("cfd.output.progress_every", "print a progress line every this many steps").defaults("10").at_least(1);
  s.quantity("cfd.output.snapshot_interval", Dimension::time, "VTU snapshot interval (0: none)").defaults("1 s").at_least(0.0);
  s.quantity("cfd.output.slice_interval", Dimension::time, "plane-slice interval (0: none)").defaults("1 s").at_least(0.0);
  s.quantity("cfd.output.probe_interval", Dimension::time, "probe sampling interval (0: every step)").defaults("0.01 s").at_least(0.0);
  s.quantity("cfd.output.checkpoint_interval", Dimension::time, "checkpoint interval (0: at the end only)")
      .defaults("5 s")
      .at_least(0.0);
  s.section_list("cfd.output.slices", "plane slices: origin + s u_axis + t v_axis, s, t in [0, 1]");
  s.text("cfd.output.slices[].name", "file name stem").required();
  s.vector3("cfd.output.slices[].origin", Dimension::length, "corner of the plane, Earth frame").required();
  s.vector3("cfd.output.slices[].u_axis", Dimension::length, "first edge of the plane").required();
  s.vector3("cfd.output.slices[].v_axis", Dimension::length, "second edge of the plane").required();
  s.integer("cfd.output.slices[].nu", "points along u_axis").defaults("101").at_least(2);
  s.integer("cfd.output.slices[].nv", "points along v_axis").defaults("41").at_least(2);
  s.section_list("cfd.output.probes", "points whose state is recorded every probe_interval");
  s.text("cfd.output.probes[].name", "column prefix").required();
  s.vector3("cfd.output.probes[].position", Dimension::length, "Earth frame position").required();

  s.section("cfd.airwake_database", "one-way airwake database: a lattice sampled every interval (rotor-free runs)");
  s.vector3("cfd.airwake_database.lower", Dimension::length, "lattice corner (min x, y, z)").required();
  s.vector3("cfd.airwake_database.upper", Dimension::length, "lattice corner (max x, y, z)").required();
  s.integer("cfd.airwake_database.nx", "lattice points along x").defaults("21").at_least(2);
  s.integer("cfd.airwake_database.ny", "lattice points along y").defaults("21").at_least(2);
  s.integer("cfd.airwake_database.nz", "lattice points along z").defaults("11").at_least(2);
  s.quantity("cfd.airwake_database.interval", Dimension::time, "sampling interval").defaults("0.05 s").positive();
  s.text("cfd.airwake_database.file", "output file (relative to --out)").defaults("airwake.rsaw");
  s.boolean("cfd.airwake_database.after_trim",
            "true: the rotor-free run first spins the flow up for coupling.trim_time (the two-way run's trim flow) "
            "and frames are stamped on the coupled clock (CFD time - trim_time), so one-way and two-way start from "
            "the same spun-up airwake; the run then ends at trim_time + duration. false: from the impulsive start")
      .defaults("false");

  mesh::declare_cfd_mesh_keys(s);
  source::declare_rotor_source_keys(s, registries.rotors);
  source::declare_rotor_source_rules(s, registries.rotors);
}

casefile::Schema cfd_schema() { return cfd_schema(builtin_registries()); }

casefile::Schema cfd_schema(const Registries& registries) {
  casefile::Schema s;
  casefile::declare_common_keys(s);
  declare_cfd_keys(s, registries);
  s.section_owned_elsewhere("flightsim", "read by rotorship-flightsim");
  return s;
}

}  // namespace rotorship::cfd::app
