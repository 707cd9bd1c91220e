#include "coupling/protocol/participant.hpp"

#include <cmath>
#include <thread>

#include "coupling/protocol/atomic_file.hpp"
#include "coupling/protocol/backoff.hpp"
#include "coupling/protocol/data_file.hpp"
#include "coupling/protocol/exit_guard.hpp"
#include "coupling/protocol/host.hpp"
#include "coupling/protocol/liveness.hpp"
#include "coupling/protocol/text_record.hpp"

namespace rotorship::protocol {

namespace {

using Clock = std::chrono::steady_clock;

std::chrono::nanoseconds seconds(double s) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(s));
}

std::string side_name(Side s) { return std::string(to_string(s)); }

// The run id a protocol file names, or "" for files that carry none (temporaries).
std::string run_of_file(const std::filesystem::path& path, const std::string& name, const ExchangeAccess& access) {
  const auto text = read_file_if_exists(path, access);
  if (!text) return {};
  const std::string where = path.string();
  if (name.starts_with("hello.")) return parse_hello(*text, where).run;
  if (name.starts_with("alive.")) return parse_alive(*text, where).run;
  if (name.starts_with("exit.")) return parse_exit(*text, where).run;
  if (name.ends_with(".flag")) return parse_flag(*text, where).run;
  if (name.ends_with(".dat")) {
    std::string run = data_file_run(*text);
    if (run.empty()) throw ProtocolError(where + ": not a rotorship data file (no header)");
    return run;
  }
  return {};
}

}  // namespace

struct Participant::Impl {
  /// Old contents swapped out by this side's writes, unlinked once the side
  /// starts waiting (off the critical path of the round trip).
  std::vector<std::string> pending_unlinks;
  std::optional<Heartbeat> heartbeat;
  std::optional<PeerWatch> watch;
  Clock::time_point last_liveness_check = Clock::now();
  std::chrono::nanoseconds liveness_interval{};
};

/// When the start-up must be done by, and how that limit reads in an error.
struct Participant::Startup {
  Clock::time_point deadline;
  std::string limit;
};

Participant::Participant(Side side, std::filesystem::path exchange_dir, ParticipantOptions options)
    : m_side(side), m_dir(std::move(exchange_dir)), m_options(std::move(options)),
      m_access(ExchangeAccess::from_shared_group(m_options.shared_group)), m_last_step(k_no_step),
      m_impl(std::make_unique<Impl>()) {
  const std::string me = side_name(m_side);
  if (!(m_options.peer_timeout > 0.0))
    throw ProtocolError(me + ": peer_timeout " + std::to_string(m_options.peer_timeout) + " s must be > 0");
  if (!(m_options.startup_timeout >= 0.0))
    throw ProtocolError(me + ": startup_timeout must be >= 0");
  m_impl->liveness_interval = seconds(std::min(0.1, m_options.peer_timeout / 10.0));
  const Startup startup{
      m_options.startup_clock_start.value_or(Clock::now()) + seconds(m_options.startup_timeout),
      std::to_string(m_options.startup_timeout) + " s (startup_timeout, counted from " +
          (m_options.startup_clock_start ? "this program's start)" : "joining)")};

  join_session(startup);
  check_directory_is_this_run();
  write_own_files();
  try {
    say_hello();
    wait_for_peer_hello(startup);
  } catch (const std::exception& e) {
    try {
      finish(ExitStatus::error, std::string("start-up failed: ") + e.what());
    } catch (...) {
    }
    throw;
  }
}

// 1. The session, written by the launcher (possibly just now, on another
// node), in a directory nobody else may write (checked as soon as it exists,
// before any file in it is read).
void Participant::join_session(const Startup& startup) {
  const std::string me = side_name(m_side);
  const std::filesystem::path session_path = m_dir / "session";
  bool directory_checked = false;
  for (Backoff wait(std::chrono::milliseconds(1), std::chrono::milliseconds(100));; wait.sleep()) {
    if (!directory_checked) {
      std::error_code ec;
      if (std::filesystem::exists(m_dir, ec)) {
        m_access.check_directory(m_dir);
        directory_checked = true;
      }
    }
    if (directory_checked && read_file_if_exists(session_path, m_access)) break;
    if (Clock::now() > startup.deadline)
      throw ProtocolError(session_path.string() + ": missing after " + startup.limit +
                          ": the launcher must create it (rotorship-session create --dir " + m_dir.string() +
                          " ...) before " + me + " starts");
  }
  m_session = read_session(m_dir, m_access);
  if (m_session.protocol_version != k_protocol_version)
    throw ProtocolError(session_path.string() + ": protocol version " + std::to_string(m_session.protocol_version) +
                        ", this " + me + " speaks version " + std::to_string(k_protocol_version));
  if (!m_options.case_hash.empty() && m_options.case_hash != m_session.case_hash)
    throw ProtocolError(session_path.string() + ": case hash '" + m_session.case_hash + "', but " + me +
                        " read a case with hash '" + m_options.case_hash + "' (different case files?)");
  if (m_options.coupling_step > 0.0 &&
      std::abs(m_options.coupling_step - m_session.coupling_step) > 1e-12 * m_session.coupling_step)
    throw ProtocolError(session_path.string() + ": coupling step " + std::to_string(m_session.coupling_step) +
                        " s, but " + me + " steps " + std::to_string(m_options.coupling_step) + " s");
  if (m_options.restart_step != m_session.restart_step)
    throw ProtocolError(session_path.string() + ": restart step " + std::to_string(m_session.restart_step) + ", but " +
                        me + " restarts from step " + std::to_string(m_options.restart_step));
  if (!m_options.parent_run.empty() && m_options.parent_run != m_session.parent_run)
    throw ProtocolError(session_path.string() + ": continues run '" + m_session.parent_run + "', but " + me +
                        " resumes from a checkpoint of run " + m_options.parent_run +
                        " (create the session with --parent " + m_options.parent_run + ")");
}

// 2. Nothing of another run, and no other process of this side in this run.
void Participant::check_directory_is_this_run() const {
  const std::string me = side_name(m_side);
  const std::string& run = m_session.run;
  for (const std::string& name : protocol_files_in(m_dir)) {
    if (name == "session") continue;
    const std::string other = run_of_file(m_dir / name, name, m_access);
    if (!other.empty() && other != run)
      throw ProtocolError(m_dir.string() + ": " + name + " belongs to run " + other + " but session is run " + run +
                          ": the directory holds another run's files; use one fresh exchange directory per run");
  }
  if (const auto text = read_file_if_exists(m_dir / file_name_hello(m_side), m_access)) {
    const HelloRecord other = parse_hello(*text, (m_dir / file_name_hello(m_side)).string());
    throw ProtocolError((m_dir / file_name_hello(m_side)).string() + ": another " + me + " (pid " +
                        std::to_string(other.pid) + " on " + other.host + ") already joined run " + run +
                        "; start a new run in a fresh directory");
  }
}

// 3. This side's files: flag (0), alive, exit guard (the hello follows).
void Participant::write_own_files() {
  const std::string& run = m_session.run;
  const double period = m_options.heartbeat_period > 0.0 ? m_options.heartbeat_period
                                                         : std::min(1.0, m_options.peer_timeout / 5.0);
  m_next_step = m_session.restart_step;
  set_flag(m_side, Check::wait, m_session.restart_step - 1);
  AliveRecord alive;
  alive.side = m_side;
  alive.run = run;
  alive.host = host_name();
  alive.pid = process_id();
  m_impl->heartbeat.emplace(m_dir, alive, &m_last_step, seconds(period), m_access);
  // The guard writes the status, step and reason lines itself.
  TextRecord r("rotorship-exit");
  r.set("side", side_name(m_side)).set("run", run).set("host", alive.host).set("pid", std::int64_t{alive.pid});
  const std::string text = r.to_string();
  m_guard_slot =
      arm_exit_guard(m_dir.string(), file_name_exit(m_side), text, &m_last_step, m_options.handle_signals, m_access);
}

void Participant::say_hello() {
  HelloRecord hello;
  hello.side = m_side;
  hello.run = m_session.run;
  hello.protocol_version = k_protocol_version;
  hello.host = host_name();
  hello.pid = process_id();
  hello.restart_step = m_session.restart_step;
  hello.parent_run = m_session.parent_run;
  write_file_atomic(m_dir, file_name_hello(m_side), format_hello(hello), m_access);
}

// 4. The peer's hello, checked against the session; then the peer is watched.
void Participant::wait_for_peer_hello(const Startup& startup) {
  const std::string me = side_name(m_side);
  const Side peer = peer_of(m_side);
  const std::string peer_name = side_name(peer);
  const std::string& run = m_session.run;
  const std::filesystem::path peer_hello = m_dir / file_name_hello(peer);
  for (Backoff wait(std::chrono::milliseconds(1), std::chrono::milliseconds(50));; wait.sleep()) {
    if (const auto text = read_file_if_exists(peer_hello, m_access)) {
      m_peer_hello = parse_hello(*text, peer_hello.string());
      break;
    }
    if (const auto exit = read_exit_record(m_dir, peer, run, m_access))
      throw PeerError(peer_name, exit->step, exit->reason,
                      "peer " + peer_name + " stopped (status " + std::string(to_string(exit->status)) +
                          ") before saying hello: " + exit->reason);
    if (Clock::now() > startup.deadline)
      throw ProtocolError(peer_hello.string() + ": peer " + peer_name + " did not say hello within " + startup.limit);
  }
  const std::string where = peer_hello.string();
  if (m_peer_hello.side != peer) throw ProtocolError(where + ": names side " + side_name(m_peer_hello.side));
  if (m_peer_hello.run != run)
    throw ProtocolError(where + ": belongs to run " + m_peer_hello.run + " but session is run " + run);
  if (m_peer_hello.protocol_version != k_protocol_version)
    throw ProtocolError(where + ": peer speaks protocol version " + std::to_string(m_peer_hello.protocol_version) +
                        ", this " + me + " speaks " + std::to_string(k_protocol_version));
  if (m_peer_hello.restart_step != m_session.restart_step)
    throw ProtocolError(where + ": peer restarts from step " + std::to_string(m_peer_hello.restart_step) +
                        ", session says " + std::to_string(m_session.restart_step));
  m_impl->watch.emplace(m_dir, m_peer_hello, run, seconds(m_options.peer_timeout), m_access);
}

Participant::~Participant() {
  if (m_phase == Phase::finished) return;
  try {
    finish(ExitStatus::error, std::uncaught_exceptions() > 0
                                  ? "Participant destroyed by an exception before finish()"
                                  : "Participant destroyed without finish()");
  } catch (...) {
  }
}

void Participant::require(Side side, const char* call) const {
  if (m_phase == Phase::finished)
    throw ProtocolError(std::string(call) + ": called after finish() on " + side_name(m_side));
  if (m_side != side)
    throw ProtocolError(std::string(call) + ": a " + side_name(side) + " call, made on the " + side_name(m_side) +
                        " participant");
}

std::int64_t Participant::known_peer_step() const {
  // The peer has completed every step this side has already completed.
  return (m_next_step > m_session.restart_step || m_trim_done) ? m_next_step - 1 : k_no_step;
}

void Participant::set_flag(Side owner, Check check, std::int64_t step) {
  write_file_atomic(m_dir, file_name_flag(owner), format_flag(Flag{check, m_session.run, step}), m_access,
                    &m_impl->pending_unlinks);
}

std::string Participant::read_data(const std::string& name, std::int64_t step) {
  const std::filesystem::path path = m_dir / name;
  auto text = read_file_if_exists(path, m_access);
  if (!text)
    throw ProtocolError(path.string() + " (step " + std::to_string(step) + "): missing although " +
                        file_name_flag(peer_of(m_side)) + " announced it");
  return std::move(*text);
}

std::string Participant::wait_for_peer_data(Side flag_owner, Check check, std::int64_t step, const std::string& what) {
  const std::filesystem::path path = m_dir / file_name_flag(flag_owner);
  const std::string where = path.string();
  const std::string waiting_for = side_name(m_side) + " waits for " + what + " " + describe_step(step);
  std::optional<Clock::time_point> stale_since;
  unlink_all(m_impl->pending_unlinks);
  auto flag_ready = [&]() {
    const auto text = read_file_if_exists(path, m_access);
    if (!text) throw ProtocolError(where + ": missing (flag files exist from the start and are only replaced)");
    const Flag flag = parse_flag(*text, where);
    if (judge_flag(flag, m_session.run, check, step, where) == FlagVerdict::ready) return true;
    if (flag.check == check) {  // an older step still announced: stale, never read as new
      if (!stale_since) stale_since = Clock::now();
      if (Clock::now() - *stale_since > seconds(m_options.peer_timeout))
        throw ProtocolError(where + ": still announces step " + std::to_string(flag.step) + " after " +
                            std::to_string(m_options.peer_timeout) + " s while " + describe_step(step) +
                            " is expected (its reset to 0 was lost?)");
    }
    return false;
  };
  for (Backoff backoff;; backoff.sleep()) {
    if (flag_ready()) return what;
    const auto now = Clock::now();
    if (now - m_impl->last_liveness_check >= m_impl->liveness_interval) {
      m_impl->last_liveness_check = now;
      try {
        m_impl->watch->check(waiting_for, known_peer_step());
      } catch (const PeerError&) {
        if (flag_ready()) return what;  // it announced, then stopped: the data is there
        throw;
      }
    }
  }
}

void Participant::wait_until_taken(const std::string& what) {
  unlink_all(m_impl->pending_unlinks);
  if (!m_announced) return;
  const std::filesystem::path path = m_dir / file_name_flag(m_side);
  const std::string where = path.string();
  const std::string waiting_for =
      side_name(m_side) + " waits for " + side_name(peer_of(m_side)) + " to take " + what + " " +
      describe_step(m_announced_step);
  for (Backoff backoff;; backoff.sleep()) {
    const auto text = read_file_if_exists(path, m_access);
    if (!text) throw ProtocolError(where + ": missing (flag files exist from the start and are only replaced)");
    const Flag flag = parse_flag(*text, where);
    if (flag.run != m_session.run)
      throw ProtocolError(where + ": belongs to run " + flag.run + ", this run is " + m_session.run);
    if (flag.check == Check::wait) {
      m_announced = false;
      return;
    }
    if (flag.step != m_announced_step)
      throw ProtocolError(where + ": announces step " + std::to_string(flag.step) + " but this side announced " +
                          std::to_string(m_announced_step) + " (another writer?)");
    const auto now = Clock::now();
    if (now - m_impl->last_liveness_check >= m_impl->liveness_interval) {
      m_impl->last_liveness_check = now;
      m_impl->watch->check(waiting_for, known_peer_step());
    }
  }
}

void Participant::send_trim(const LoadsMessage& trim) {
  require(Side::flightsim, "send_trim");
  if (m_trim_done || m_phase != Phase::start || m_announced)
    throw ProtocolError("send_trim: the trim message goes first, once (" + m_dir.string() + ")");
  if (trim.step != -1)
    throw ProtocolError("send_trim: the trim message carries step -1, got step " + std::to_string(trim.step));
  const std::string bytes = encode_loads(trim, DataKind::trim, m_session.run);
  write_file_atomic(m_dir, data_file_name(DataKind::trim), bytes, m_access, &m_impl->pending_unlinks);
  set_flag(m_side, Check::trim, -1);
  m_announced = true;
  m_announced_step = -1;
  m_trim_done = true;
  m_last_step = -1;
}

void Participant::send_loads(const LoadsMessage& loads) {
  require(Side::flightsim, "send_loads");
  if (m_phase == Phase::velocities_pending)
    throw ProtocolError("send_loads: step " + std::to_string(loads.step) + " sent before the velocities of step " +
                        std::to_string(m_next_step) + " were received");
  if (loads.step != m_next_step)
    throw ProtocolError("send_loads: message carries step " + std::to_string(loads.step) + ", expected step " +
                        std::to_string(m_next_step));
  const std::string bytes = encode_loads(loads, DataKind::loads, m_session.run);
  wait_until_taken(m_announced_step == -1 ? "trim.dat" : "loads.dat");
  write_file_atomic(m_dir, data_file_name(DataKind::loads), bytes, m_access, &m_impl->pending_unlinks);
  set_flag(m_side, Check::ready, loads.step);
  m_announced = true;
  m_announced_step = loads.step;
  m_expected_points = loads.sample_points.size();
  m_phase = Phase::velocities_pending;
  m_last_step = loads.step;
}

VelocitiesMessage Participant::receive_velocities(std::int64_t step) {
  require(Side::flightsim, "receive_velocities");
  if (m_phase != Phase::velocities_pending || step != m_next_step)
    throw ProtocolError("receive_velocities: step " + std::to_string(step) + " asked, but the last loads sent were " +
                        (m_phase == Phase::velocities_pending ? "for step " + std::to_string(m_next_step)
                                                              : std::string("already answered (or none sent)")));
  const std::string name(data_file_name(DataKind::velocities));
  wait_for_peer_data(Side::cfd, Check::ready, step, name);
  VelocitiesMessage v = decode_velocities(read_data(name, step), m_session.run, step, (m_dir / name).string());
  if (v.velocity.size() != m_expected_points)
    throw ProtocolError((m_dir / name).string() + " (step " + std::to_string(step) + "): " +
                        std::to_string(v.velocity.size()) + " velocities for " + std::to_string(m_expected_points) +
                        " requested points");
  set_flag(Side::cfd, Check::wait, step);
  ++m_next_step;
  m_phase = Phase::start;
  m_last_step = step;
  return v;
}

LoadsMessage Participant::receive_trim() {
  require(Side::cfd, "receive_trim");
  if (m_trim_done || m_phase != Phase::start || m_next_step != m_session.restart_step)
    throw ProtocolError("receive_trim: the trim message comes first, once (" + m_dir.string() + ")");
  const std::string name(data_file_name(DataKind::trim));
  wait_for_peer_data(Side::flightsim, Check::trim, -1, name);
  LoadsMessage trim = decode_loads(read_data(name, -1), DataKind::trim, m_session.run, -1, (m_dir / name).string());
  set_flag(Side::flightsim, Check::wait, -1);
  m_trim_done = true;
  m_last_step = -1;
  return trim;
}

LoadsMessage Participant::receive_loads(std::int64_t step) {
  require(Side::cfd, "receive_loads");
  if (m_phase == Phase::loads_pending)
    throw ProtocolError("receive_loads: step " + std::to_string(step) + " asked before the velocities of step " +
                        std::to_string(m_next_step) + " were sent");
  if (step != m_next_step)
    throw ProtocolError("receive_loads: step " + std::to_string(step) + " asked, expected step " +
                        std::to_string(m_next_step));
  const std::string name(data_file_name(DataKind::loads));
  wait_for_peer_data(Side::flightsim, Check::ready, step, name);
  LoadsMessage loads =
      decode_loads(read_data(name, step), DataKind::loads, m_session.run, step, (m_dir / name).string());
  set_flag(Side::flightsim, Check::wait, step);
  m_expected_points = loads.sample_points.size();
  m_phase = Phase::loads_pending;
  m_last_step = step;
  return loads;
}

void Participant::send_velocities(const VelocitiesMessage& velocities) {
  require(Side::cfd, "send_velocities");
  if (m_phase != Phase::loads_pending || velocities.step != m_next_step)
    throw ProtocolError("send_velocities: message carries step " + std::to_string(velocities.step) +
                        (m_phase == Phase::loads_pending ? ", the loads received were for step " + std::to_string(m_next_step)
                                                         : std::string(", but no loads are waiting for an answer")));
  if (velocities.velocity.size() != m_expected_points)
    throw ProtocolError("send_velocities: step " + std::to_string(velocities.step) + " carries " +
                        std::to_string(velocities.velocity.size()) + " velocities for " +
                        std::to_string(m_expected_points) + " requested points");
  const std::string bytes = encode_velocities(velocities, m_session.run);
  wait_until_taken("velocities.dat");
  write_file_atomic(m_dir, data_file_name(DataKind::velocities), bytes, m_access, &m_impl->pending_unlinks);
  set_flag(m_side, Check::ready, velocities.step);
  m_announced = true;
  m_announced_step = velocities.step;
  ++m_next_step;
  m_phase = Phase::start;
  m_last_step = velocities.step;
}

void Participant::finish(ExitStatus status, const std::string& reason) {
  if (m_phase == Phase::finished) return;
  m_phase = Phase::finished;
  ExitRecord e;
  e.side = m_side;
  e.run = m_session.run;
  e.status = status;
  e.host = host_name();
  e.pid = process_id();
  e.step = m_last_step.load();
  e.reason = reason;
  disarm_exit_guard(m_guard_slot);
  if (m_impl->heartbeat) m_impl->heartbeat->stop();
  unlink_all(m_impl->pending_unlinks);
  write_file_atomic(m_dir, file_name_exit(m_side), format_exit(e), m_access);
}

}  // namespace rotorship::protocol
