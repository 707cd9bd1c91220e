// rotorship-flightsim CASE.yaml --mode none|one-way|two-way [--out DIR]
// Trims (Pitt-Peters), prints the trim, writes the linear model, flies the
// case's trajectory with the pilot model and writes history.csv and a PNG.
// Two-way: a checkpoint every coupling.checkpoint_interval steps (and when the
// run stops on an error or a signal) under <out>/checkpoints/flightsim;
// --restart FILE resumes from one (flightsim/io/sim_checkpoint.hpp).

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>

#include "coupling/protocol/exit_before_joining.hpp"
#include "coupling/protocol/output_directory.hpp"
#include "coupling/protocol/participant.hpp"
#include "coupling/protocol/process_clock.hpp"
#include "coupling/protocol/stop_request.hpp"
#include "coupling/resources/shared_data.hpp"
#include "coupling/units/units.hpp"
#include "flightsim/gust/airwake_field.hpp"
#include "flightsim/io/flightsim_keys.hpp"
#include "flightsim/io/history_writer.hpp"
#include "flightsim/io/loads_message.hpp"
#include "flightsim/io/sim_checkpoint.hpp"
#include "flightsim/model/simulation.hpp"
#include "flightsim/model/uh60a_model.hpp"
#include "flightsim/trim/trim.hpp"
#include "coupling/log/cformat.hpp"
#include "coupling/log/logger.hpp"
#include "coupling/log/status_line.hpp"

namespace fs = rotorship::flightsim;
namespace rp = rotorship::protocol;
namespace un = rotorship::units;

namespace {

namespace log = rotorship::log;
const log::Logger k_log{"flightsim"};

/// The UH-60A of the case (mass, CG, atmosphere, options of the mode).
fs::Uh60aModel make_aircraft(const fs::FlightsimCase& c) {
  const auto data = fs::load_uh60a_data(c.aircraft_data.empty() ? fs::default_uh60a_directory()
                                                                  : std::filesystem::path(c.aircraft_data));
  fs::AircraftConfig cfg;
  cfg.gross_mass = c.gross_mass;
  cfg.cg_station_in = {c.cg_fs_in, c.cg_wl_in};
  cfg.density = c.density;
  cfg.speed_of_sound = c.speed_of_sound;
  fs::ModelOptions opt;
  opt.ground_effect = c.ground_effect && c.mode == "none";
  opt.yawed_flow = c.yawed_flow;
  return fs::Uh60aModel(data, cfg, opt);
}

/// Trims at the first waypoint, prints the trim and writes linear_model.txt.
fs::TrimResult trim_and_report(const fs::Trimmer& trimmer, const fs::FlightsimCase& c, const std::string& out_dir) {
  fs::TrimTarget target;
  target.position = c.waypoints.front().position;
  target.heading = c.waypoints.front().heading;
  target.velocity_earth = c.ground_speed * fs::Vec3(std::cos(c.track), std::sin(c.track), 0.0);
  const fs::TrimResult trim = trimmer.trim(target);
  k_log.info(log::cformat("trim (%s, %.0f lb, %.1f kt ground speed, wind %.1f kt from %.0f deg), %d Newton iterations",
                          c.name.c_str(), c.gross_mass / un::lb, c.ground_speed * un::per_kt, c.wind.speed * un::per_kt,
                          c.wind.from_direction * un::per_deg, trim.iterations));
  k_log.info(log::cformat("  controls: lateral %.3f in, longitudinal %.3f in, collective %.3f in, pedals %.3f in",
                          trim.controls.lateral_in, trim.controls.longitudinal_in, trim.controls.collective_in,
                          trim.controls.pedal_in));
  k_log.info(
      log::cformat("  attitude: roll %.3f deg, pitch %.3f deg; thrust %.0f lbf, lambda0 %.4f, tail rotor %.0f lbf",
                   trim.roll * un::per_deg, trim.pitch * un::per_deg, trim.thrust / un::lbf, trim.lambda0,
                   trim.tail_thrust / un::lbf));
  k_log.info(log::cformat("  residuals: max mean acceleration %.2e, max periodicity %.2e",
                          trim.max_acceleration_residual, trim.max_periodicity_residual));
  const auto lin = trimmer.linearise(trim);
  std::ofstream(std::filesystem::path(out_dir) / "linear_model.txt") << fs::Trimmer::format_linear(lin);
  std::string eigenvalues = "  eigenvalues (1/s):";
  for (int i = 0; i < lin.eigenvalues.size(); ++i)
    eigenvalues += log::cformat(" %.3f%+.3fi", lin.eigenvalues[i].real(), lin.eigenvalues[i].imag());
  k_log.info(eigenvalues);
  k_log.info("  linear model: " + (std::filesystem::path(out_dir) / "linear_model.txt").string());
  return trim;
}

/// --restart FILE: the checkpoint a two-way run resumes from, checked against this case and aircraft.
std::optional<fs::SimCheckpoint> read_resume(const std::string& restart_file, const fs::FlightsimCase& c,
                                             const rotorship::casefile::CaseFile& cf, const fs::Aircraft& aircraft) {
  if (restart_file.empty()) return std::nullopt;
  if (c.mode != "two-way") throw std::runtime_error("--restart resumes two-way runs; this run's mode is " + c.mode);
  fs::SimCheckpoint resume = fs::read_sim_checkpoint(restart_file);
  if (resume.case_hash != cf.content_hash())
    throw std::runtime_error(restart_file + " was written for a case with hash " + resume.case_hash + ", " +
                             cf.path().string() + " has hash " + cf.content_hash() + " (another case file, or it changed)");
  const int count = aircraft.layout().count();
  if (resume.state.size() != static_cast<std::size_t>(count))
    throw std::runtime_error(restart_file + " holds " + std::to_string(resume.state.size()) +
                             " states, this aircraft model has " + std::to_string(count));
  k_log.info(log::cformat("two-way: resuming run %s at coupling step %lld (t = %.4f s) from %s", resume.run.c_str(),
                          static_cast<long long>(resume.step), resume.time, restart_file.c_str()));
  return resume;
}

/// Two-way: the exchange directory (coupling.exchange_dir or --exchange, else <out>/exchange).
std::filesystem::path exchange_directory(const fs::FlightsimCase& c, const std::string& out_dir) {
  return c.exchange_dir.empty() ? std::filesystem::path(out_dir) / "exchange" : std::filesystem::path(c.exchange_dir);
}

/// Two-way: joins the exchange and sends the trim, unless it resumes (nullptr in the other modes).
/// `joining` is set once the Participant takes over telling the CFD how this side stops.
std::unique_ptr<rp::Participant> join_exchange(const fs::FlightsimCase& c, const rotorship::casefile::CaseFile& cf,
                                               const std::string& out_dir, const fs::Aircraft& aircraft,
                                               const fs::TrimResult& trim, const fs::AirVelocityField& wind,
                                               const std::optional<fs::SimCheckpoint>& resume, bool& joining) {
  if (c.mode != "two-way") return nullptr;
  const std::filesystem::path dir = exchange_directory(c, out_dir);
  rp::ParticipantOptions po;
  po.peer_timeout = c.peer_timeout;
  po.startup_timeout = c.startup_timeout;
  po.startup_clock_start = rp::process_start_time();
  po.case_hash = cf.content_hash();
  po.coupling_step = c.step;
  po.shared_group = cf.text("coupling.shared_group");
  po.restart_step = resume ? resume->step : 0;
  if (resume) po.parent_run = resume->run;
  k_log.info(log::cformat("two-way: joining the exchange in %s", dir.c_str()));
  // A first SIGTERM/SIGINT/SIGHUP stops at the next step with its checkpoint
  // (installed first: the Participant's exit guard tells the CFD at once, then hands it on).
  rp::install_stop_request_handlers();
  joining = true;
  auto peer = std::make_unique<rp::Participant>(rp::Side::flightsim, dir, po);
  if (!resume) peer->send_trim(fs::make_loads_message(aircraft, trim.state, trim.controls, &wind, 0.0, -1, c.step));
  return peer;
}

/// One-way: the airwake database of the case (nullptr in the other modes).
std::unique_ptr<fs::AirwakeField> open_airwake(const fs::FlightsimCase& c, const rotorship::casefile::CaseFile& cf) {
  if (c.mode != "one-way") return nullptr;
  if (c.airwake_database.empty())
    throw std::runtime_error(cf.where("coupling.airwake_database") + ": mode one-way needs coupling.airwake_database");
  std::filesystem::path db = c.airwake_database;
  if (db.is_relative() && !std::filesystem::exists(db)) db = cf.path().parent_path() / db;
  auto airwake = std::make_unique<fs::AirwakeField>(fs::AirwakeField::open(db, false));
  k_log.info(log::cformat("%s (trimmed in the steady wind)", airwake->describe().c_str()));
  return airwake;
}

/// Two-way checkpoints: what a checkpoint of step n holds is taken at the top
/// of step n (`at_step`); it is written every checkpoint_interval steps and at
/// the end, and, when the run stops, the one of the step under way (`on_stop`),
/// so the run resumes at it if the CFD has the same step.
class StepCheckpoints {
 public:
  StepCheckpoints(const fs::FlightsimCase& c, const std::string& case_hash, const std::string& out_dir,
                  const std::optional<fs::SimCheckpoint>& resume)
      : m_interval(c.checkpoint_interval), m_case_hash(case_hash),
        m_dir(std::filesystem::path(out_dir) / "checkpoints" / "flightsim"),
        m_resumed_at(resume ? resume->step : -1) {}

  void at_step(long n, long n_steps, const std::string& run, const fs::Simulation& sim, const fs::PilotModel& pilot,
               const std::vector<fs::Vec3>& velocities_in_use, const fs::HistoryWriter& hist) {
    m_at = {run, m_case_hash, n, sim.time(), "interval", {}, pilot.integrators(), velocities_in_use, {}};
    const fs::State& x = sim.state();
    m_at.state.assign(x.data(), x.data() + x.size());
    m_history_bytes = hist.text().size();
    // The interval's steps, and the end of the run (its final state, to compare a resumed run with).
    if (m_interval > 0 && (n % m_interval == 0 || n == n_steps) && n != m_resumed_at) {
      m_at.reason = n == n_steps ? "end of run" : "interval";
      m_at.history = hist.text();
      fs::write_sim_checkpoint(m_dir, m_at);
      m_at.history.clear();
    }
  }

  /// Writes the checkpoint of the step under way; returns where, for the message.
  std::string on_stop(const std::string& why, const fs::HistoryWriter& hist) {
    std::string where = "at coupling step " + std::to_string(m_at.step);
    try {
      m_at.reason = "stopped: " + why;
      m_at.history = hist.text().substr(0, m_history_bytes);
      fs::write_sim_checkpoint(m_dir, m_at, 1 << 30);
      where += "; its checkpoint " + fs::sim_checkpoint_path(m_dir, m_at.step).string();
    } catch (const std::exception& w) {
      where += std::string("; no checkpoint: ") + w.what();
    }
    return where;
  }

 private:
  std::int64_t m_interval;
  std::string m_case_hash;
  std::filesystem::path m_dir;
  std::int64_t m_resumed_at;
  fs::SimCheckpoint m_at;
  std::size_t m_history_bytes = 0;  // hist.text()'s length at the top of the step
};

/// Flies the case from the trim (or a checkpoint): pilot, history, and in
/// two-way the exchange and the checkpoints every step.
void fly(const fs::FlightsimCase& c, const fs::Aircraft& aircraft, const fs::TrimResult& trim,
         const fs::AirVelocityField& wind, const fs::AirVelocityField* flight_field, rp::Participant* peer,
         const std::string& out_dir, const std::string& case_hash, const std::optional<fs::SimCheckpoint>& resume) {
  fs::ExchangedVelocities exchanged;
  fs::Simulation sim(aircraft, flight_field, trim.state, c.step, c.substeps);
  fs::PilotModel pilot(c.gains, fs::Trajectory(c.waypoints), {trim.controls, trim.roll, trim.pitch});
  std::vector<fs::Vec3> velocities_in_use;  // the CFD's answer to step n-1
  long n_first = 0;
  if (resume) {
    fs::State x0(static_cast<Eigen::Index>(resume->state.size()));
    for (std::size_t i = 0; i < resume->state.size(); ++i) x0[static_cast<Eigen::Index>(i)] = resume->state[i];
    sim.restore(x0, resume->time);
    pilot.restore_integrators(resume->pilot);
    velocities_in_use = resume->velocities;
    if (!velocities_in_use.empty()) {
      exchanged.set(velocities_in_use);
      sim.set_field(&exchanged);
    }
    n_first = resume->step;
  }
  fs::HistoryWriter hist(std::filesystem::path(out_dir) / "history.csv", resume ? resume->history : std::string());
  StepCheckpoints checkpoints(c, case_hash, out_dir, resume);
  const long n_steps = std::lround(c.duration / c.step);
  const long every = std::max(1L, std::lround(c.output_interval / c.step));
  fs::StickInputs u = trim.controls;
  const auto wall0 = std::chrono::steady_clock::now();
  auto last_print = wall0;
  const log::StatusLine status("flightsim");
  try {
  for (long n = n_first; n <= n_steps; ++n) {
    if (peer) {
      checkpoints.at_step(n, n_steps, peer->session().run, sim, pilot, velocities_in_use, hist);
      if (const int sig = rp::stop_requested())
        throw std::runtime_error(std::string("terminated by ") + rp::signal_text(sig));
    }
    const fs::State& x = sim.state();
    if (c.pilot_on)
      u = pilot.controls(sim.time(), sim.position(), sim.velocity_earth(), fs::euler_angles(x),
                         x.segment<3>(fs::idx::rate), c.step);
    // the pilot's own reference (its path), also when the pilot is off
    if (n % every == 0) hist.write(sim.time(), x, u, sim.outputs(u), pilot.path().at(sim.time()));
    if (n == n_steps) break;
    if (peer)
      peer->send_loads(fs::make_loads_message(aircraft, x, u, n == 0 ? &wind : &exchanged, sim.time(), n, c.step));
    sim.step(u);
    if (peer) {
      velocities_in_use = fs::to_vectors(peer->receive_velocities(n));
      exchanged.set(velocities_in_use);
      sim.set_field(&exchanged);  // from step 1 on: the CFD's velocities, one step behind (the paper's staggering)
    }
    const auto now = std::chrono::steady_clock::now();
    if (now - last_print > std::chrono::seconds(1) || n + 1 == n_steps) {
      const double wall = std::chrono::duration<double>(now - wall0).count();
      const double rate = (n + 1 - n_first) / std::max(wall, 1e-9);
      status.show(log::cformat("\r  t = %7.2f s of %.2f s, %8.0f steps/s, ETA %5.1f s ", sim.time(), c.duration, rate,
                               (n_steps - n - 1) / rate));
      last_print = now;
    }
  }
  } catch (const std::exception& e) {
    // The cause and the step to the CFD, with the checkpoint of the step under way.
    if (!peer) throw;
    const std::string where = checkpoints.on_stop(e.what(), hist);
    status.show("\n");  // ends the status line
    k_log.error("rotorship-flightsim: stopped " + where);
    peer->finish(rp::stop_requested() ? rp::ExitStatus::signal : rp::ExitStatus::error,
                 "rotorship-flightsim stopped " + where + ": " + e.what());
    throw;
  }
  status.show("\n");
  hist.close();
}

/// history.png from history.csv with the shipped plot script.
void plot(const fs::FlightsimCase& c, const std::string& out_dir) {
  const std::string script = rotorship::resources::shared_data("flightsim/io/plot_history.py").string();
  const std::string cmd = "/usr/bin/python3 '" + script + "' '" + out_dir + "/history.csv' '" + out_dir +
                          "/history.png' '" + c.name + " (" + c.mode + ")'";
  if (std::system(cmd.c_str()) == 0) k_log.info(log::cformat("plot: %s/history.png", out_dir.c_str()));
  else k_log.warn(log::cformat("warning: the plot failed (%s)", cmd.c_str()));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"rotorship-flightsim: UH-60A flight dynamics (GENHEL-style)"};
  app.footer(log::k_level_help);
  std::string case_path, mode, out_dir, exchange_dir, airwake_database, restart_file;
  bool no_plot = false;
  app.add_option("case", case_path, "case file (YAML)")->required();
  app.add_option("--mode", mode, "coupling mode (default: the case's coupling.mode)")
      ->check(CLI::IsMember({"none", "one-way", "two-way"}));
  app.add_option("--out", out_dir, "output directory (default: out/<case name>)");
  app.add_flag("--no-plot", no_plot, "skip the PNG");
  app.add_option("--exchange", exchange_dir, "two-way: the exchange directory (default: coupling.exchange_dir, else <out>/exchange)");
  app.add_option("--airwake-database", airwake_database, "one-way: the airwake database (default: coupling.airwake_database)");
  app.add_option("--restart", restart_file,
                 "two-way: resume from this checkpoint (<out>/checkpoints/flightsim/step_N.ckpt); the session must "
                 "name its run as parent_run and its step as restart_step (tools/rotorship run CASE --restart RUN_DIR)");
  CLI11_PARSE(app, argc, argv);
  // A failure before the exchange was joined (a case error, a trim that fails)
  // is told to the CFD at once, instead of leaving it waiting its whole
  // startup_timeout for a hello that never comes.
  std::filesystem::path exchange_path = exchange_dir;  // until the case names the mode and directory
  bool joining = false;
  auto tell_peer = [&](const std::string& reason) {
    if (!joining) rp::report_exit_before_joining(rp::Side::flightsim, exchange_path, reason);
  };
  try {
    const auto schema = fs::flightsim_schema();
    const auto cf = rotorship::casefile::CaseFile::load(case_path, schema);
    fs::FlightsimCase c = fs::read_flightsim_case(cf);
    if (!mode.empty()) c.mode = mode;
    if (!exchange_dir.empty()) c.exchange_dir = exchange_dir;
    if (!airwake_database.empty()) c.airwake_database = airwake_database;
    if (out_dir.empty()) out_dir = "out/" + c.name;
    exchange_path = c.mode == "two-way" ? exchange_directory(c, out_dir) : std::filesystem::path();
    rp::make_output_directory(out_dir);  // 0750; a world-writable one is refused

    const fs::Uh60aModel aircraft = make_aircraft(c);
    const fs::SteadyWind wind(c.wind);
    const fs::Trimmer trimmer(aircraft, &wind);
    const fs::TrimResult trim = trim_and_report(trimmer, c, out_dir);
    const std::optional<fs::SimCheckpoint> resume = read_resume(restart_file, c, cf, aircraft);
    const std::unique_ptr<rp::Participant> peer = join_exchange(c, cf, out_dir, aircraft, trim, wind, resume, joining);
    const std::unique_ptr<fs::AirwakeField> airwake = open_airwake(c, cf);
    const fs::AirVelocityField* flight_field = airwake ? static_cast<const fs::AirVelocityField*>(airwake.get()) : &wind;
    fly(c, aircraft, trim, wind, flight_field, peer.get(), out_dir, cf.content_hash(), resume);
    if (peer) peer->finish(rp::ExitStatus::ok, "flight simulation finished");
    k_log.info(log::cformat("history: %s", (std::filesystem::path(out_dir) / "history.csv").c_str()));
    if (!no_plot) plot(c, out_dir);
    return 0;
  } catch (const rotorship::casefile::CaseError& e) {
    k_log.error(std::string("rotorship-flightsim: case file errors:\n") + e.what());
    tell_peer(std::string("case file errors: ") + e.what());
    return 2;
  } catch (const std::exception& e) {
    k_log.error(log::cformat("rotorship-flightsim: error: %s", e.what()));
    tell_peer(e.what());
    return 1;
  }
}
