#pragma once
// One side of the coupled run: the only class rotorship-cfd and
// rotorship-flightsim use to talk to each other (coupling/PROTOCOL.md).
//
//   flight sim                                   CFD (rank 0 only)
//   Participant p(Side::flightsim, dir, opt);    Participant p(Side::cfd, dir, opt);
//   p.send_trim(trim);          ───────────────► LoadsMessage t = p.receive_trim();
//   for n = 0, 1, ...                            for n = 0, 1, ...
//     p.send_loads(loads_n);    ───────────────►   LoadsMessage l = p.receive_loads(n);
//     v = p.receive_velocities(n); ◄────────────   p.send_velocities(velocities_n);
//   p.finish(ExitStatus::ok, "done");            p.finish(ExitStatus::ok, "done");
//
// The paper's check parameters (Alpman et al. 2007, "Fully-Coupled Simulation
// Procedure"): the writer sets its flag to 1 (2 for trim) once its data file
// is complete; the reader sets that flag back to 0 after reading, "to prevent
// the possibility of reading old data as if it were new". Each send first
// waits for the previous announcement to be taken (its own flag back to 0),
// so the trim phase stays one-way and a flag is never overwritten unread.
//
// Every wait polls, backs off from 50 us to 20 ms, and checks the peer's
// liveness; it ends in data or in a PeerError/ProtocolError — never a hang.
// Not thread-safe: call from one thread (the CFD's rank 0; broadcast after).

#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "coupling/protocol/errors.hpp"
#include "coupling/protocol/exchange_access.hpp"
#include "coupling/protocol/flag.hpp"
#include "coupling/protocol/messages.hpp"
#include "coupling/protocol/peer_files.hpp"
#include "coupling/protocol/session.hpp"
#include "coupling/protocol/side.hpp"

namespace rotorship::protocol {

struct ParticipantOptions {
  /// s: a peer whose alive counter does not change for this long is declared gone (case key coupling.peer_timeout).
  double peer_timeout = 60.0;
  /// s: how long the constructor waits for `session` and for the peer's hello,
  /// counted from startup_clock_start (case key coupling.startup_timeout).
  double startup_timeout = 600.0;
  /// When the start-up clock started: empty = when the constructor runs; the
  /// programs pass process_start_time() so each counts from its own start.
  std::optional<std::chrono::steady_clock::time_point> startup_clock_start;
  /// s: alive.<side> refresh period; 0 picks min(1 s, peer_timeout / 5).
  double heartbeat_period = 0.0;
  /// If non-empty, must equal the session's case hash.
  std::string case_hash;
  /// s; if > 0, must equal the session's coupling step (relative difference <= 1e-12).
  double coupling_step = 0.0;
  /// The step this side restarts from (0: fresh run); must equal the session's restart_step.
  std::int64_t restart_step = 0;
  /// A side resuming from its checkpoint: the run that wrote it; if non-empty,
  /// must equal the session's parent_run (checked before hello, like restart_step).
  std::string parent_run;
  /// Write exit.<side> on SIGTERM, SIGINT and SIGHUP before the signal's default action.
  bool handle_signals = true;
  /// Group whose members may write the exchange directory (case key
  /// coupling.shared_group, for two accounts of one team); empty: only the
  /// user running this side (see exchange_access.hpp).
  std::string shared_group;
};

class Participant {
 public:
  /// Joins the run in `exchange_dir`.
  /// @pre  the launcher created `session` (create_session / rotorship-session), or
  ///       does so within startup_timeout.
  /// @post the directory passed ExchangeAccess::check_directory (nobody but
  ///       this user, or the shared group, may write it) and every file read
  ///       passed ExchangeAccess::check_file; the session was checked (protocol version, case hash, coupling step,
  ///       restart step); the directory holds no file of another run; this side's
  ///       flag (0), alive.<side> and hello.<side> are written; the heartbeat runs;
  ///       the peer's hello was seen and agrees (run, version, restart step).
  /// Throws ProtocolError (bad or foreign directory, mismatch, no peer within
  /// startup_timeout) or PeerError (the peer stopped before saying hello).
  Participant(Side side, std::filesystem::path exchange_dir, ParticipantOptions options = {});

  /// Writes exit.<side> with status error if finish() was not called.
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  // ---- flight-simulation side -------------------------------------------
  /// @pre  side() == flightsim; nothing sent yet; trim.step == -1.
  /// @post trim.dat holds `trim`; flightsim.flag = "2 ... step=-1".
  void send_trim(const LoadsMessage& trim);

  /// @pre  side() == flightsim; loads.step == next_step(); the previous step's
  ///       velocities were received (or this is the first step).
  /// @post (after the CFD has taken any earlier announcement) loads.dat holds
  ///       `loads`; flightsim.flag = "1 ... step=<loads.step>".
  void send_loads(const LoadsMessage& loads);

  /// @pre  side() == flightsim; `step` is the step of the last send_loads.
  /// @post returns the CFD's velocities for `step`, one per sample point of
  ///       those loads; cfd.flag reset to "0 ... step=<step>".
  VelocitiesMessage receive_velocities(std::int64_t step);

  // ---- CFD side ------------------------------------------------------------
  /// @pre  side() == cfd; nothing received yet.
  /// @post returns trim.dat (step -1); flightsim.flag reset to 0.
  LoadsMessage receive_trim();

  /// @pre  side() == cfd; step == next_step(); the previous step's velocities were sent.
  /// @post returns loads.dat of `step`; flightsim.flag reset to "0 ... step=<step>".
  LoadsMessage receive_loads(std::int64_t step);

  /// @pre  side() == cfd; velocities.step is the step of the last receive_loads
  ///       and holds one velocity per sample point of those loads.
  /// @post velocities.dat holds them; cfd.flag = "1 ... step=<step>".
  void send_velocities(const VelocitiesMessage& velocities);

  // ---- both ------------------------------------------------------------------
  /// Writes exit.<side> (status, this side's last step, reason) and stops the
  /// heartbeat. Idempotent; afterwards every send/receive throws ProtocolError.
  void finish(ExitStatus status, const std::string& reason);

  Side side() const { return m_side; }
  const SessionInfo& session() const { return m_session; }
  const HelloRecord& peer_hello() const { return m_peer_hello; }
  /// The coupling step the next send_loads / receive_loads must carry.
  std::int64_t next_step() const { return m_next_step; }
  const std::filesystem::path& directory() const { return m_dir; }

 private:
  struct Impl;
  enum class Phase { start, loads_pending, velocities_pending, finished };

  struct Startup;  // the start-up deadline (participant.cpp)
  // The constructor's steps, in order:
  void join_session(const Startup& startup);
  void check_directory_is_this_run() const;
  void write_own_files();
  void say_hello();
  void wait_for_peer_hello(const Startup& startup);

  void require(Side side, const char* call) const;
  std::string wait_for_peer_data(Side flag_owner, Check check, std::int64_t step, const std::string& what);
  void wait_until_taken(const std::string& what);
  std::int64_t known_peer_step() const;
  void set_flag(Side owner, Check check, std::int64_t step);
  std::string read_data(const std::string& name, std::int64_t step);

  Side m_side;
  std::filesystem::path m_dir;
  ParticipantOptions m_options;
  ExchangeAccess m_access;  ///< who may write the directory; every read and write goes through it
  SessionInfo m_session;
  HelloRecord m_peer_hello;
  std::atomic<std::int64_t> m_last_step;
  std::int64_t m_next_step = 0;
  std::int64_t m_announced_step = 0;  ///< step of this side's last flag 1/2
  bool m_announced = false;           ///< this side has an announcement the peer may not have taken
  bool m_trim_done = false;
  std::size_t m_expected_points = 0;
  Phase m_phase = Phase::start;
  int m_guard_slot = -1;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace rotorship::protocol
