#include "common_keys.hpp"

#include "ship_keys.hpp"

namespace rotorship::casefile {

void declare_common_keys(Schema& s) {
  s.text("case.name", "short name of the case, used in output file names").required();
  s.text("case.description", "what the case is and where it comes from").defaults("");

  // Sea-level ISA by default (ICAO Doc 7488).
  s.quantity("atmosphere.density", Dimension::density, "air density").defaults("1.225 kg/m^3").positive();
  s.quantity("atmosphere.pressure", Dimension::pressure, "static pressure").defaults("101325 Pa").positive();
  s.quantity("atmosphere.gamma", Dimension::dimensionless, "ratio of specific heats").defaults("1.4").at_least(1.0);

  s.quantity("wind.speed", Dimension::velocity,
             "wind speed (at wind.reference_height for a boundary-layer profile)").defaults("0 kt").at_least(0.0);
  s.quantity("wind.from_direction", Dimension::angle,
             "direction the wind blows FROM, clockwise from North (meteorological): 270 deg blows West to East")
      .defaults("0 deg");
  s.choice("wind.profile", {"uniform", "power-law", "log-law"},
           "variation of wind speed with height above the ground").defaults("uniform");
  s.quantity("wind.reference_height", Dimension::length,
             "height above the ground where the speed is wind.speed (boundary-layer profiles)").defaults("24 m").positive();
  s.quantity("wind.power_law_exponent", Dimension::dimensionless,
             "exponent a of U(h) = U_ref (h / h_ref)^a (power-law profile)").defaults("0.143").positive();
  s.quantity("wind.roughness_length", Dimension::length,
             "z0 of U(h) = U_ref ln(h / z0) / ln(h_ref / z0) (log-law profile)").defaults("0.03 m").positive();

  s.choice("coupling.mode", {"none", "one-way", "two-way"},
           "none: Pitt-Peters only; one-way: airwake database; two-way: live CFD with the rotor in it").defaults("none");
  s.quantity("coupling.step", Dimension::time, "flight-simulation step = exchange interval (the paper: 0.01 s)")
      .defaults("0.01 s").positive();
  s.quantity("coupling.duration", Dimension::time, "simulated time of the run after trim").required().positive();
  s.quantity("coupling.trim_time", Dimension::time,
             "two-way: CFD time converged with the flight simulation's trim loads before step 0 (the paper's trim phase)")
      .defaults("1 s").at_least(0.0);
  s.text("coupling.exchange_dir", "exchange directory (empty: <out>/exchange)").defaults("");
  s.text("coupling.shared_group",
         "two-way: the group whose members may write the exchange directory, for a team that runs the two programs "
         "under different accounts (the directory then belongs to that group and is not world-writable; "
         "rotorship-session create --shared-group makes it so); empty: only the user running each program")
      .defaults("");
  s.quantity("coupling.peer_timeout", Dimension::time,
             "how long a side waits without a sign of life from its peer before it stops with an error")
      .defaults("120 s").positive();
  s.quantity("coupling.startup_timeout", Dimension::time,
             "two-way: how long each program waits for the exchange session and its peer's hello, counted from "
             "its own start (give it the queue's patience when the two programs are submitted as separate jobs)")
      .defaults("600 s").positive();
  s.integer("coupling.checkpoint_interval",
            "two-way: coupling steps between the checkpoints both programs write at the same step (a run resumes "
            "from the latest step both have: tools/rotorship run CASE --restart RUN_DIR); 0: none")
      .defaults("100").at_least(0.0);
  s.text("coupling.airwake_database", "one-way mode: the airwake database file written by a rotor-free CFD run")
      .defaults("");
  declare_ship_keys(s);
}

}  // namespace rotorship::casefile
