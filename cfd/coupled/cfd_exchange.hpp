#pragma once
// The CFD's side of the exchange for every rank: rank 0 owns the
// protocol::Participant and talks to the flight simulation; the messages it
// receives are broadcast to the other ranks in the exchange's own binary
// encoding (so every rank decodes exactly the bytes rank 0 verified), and an
// error on rank 0 (a dead peer, a corrupt file) reaches every rank as the
// same exception text instead of leaving them blocked in a collective.

#include <filesystem>
#include <memory>
#include <string>

#include "cfd/parallel/communicator.hpp"
#include "coupling/protocol/messages.hpp"
#include "coupling/protocol/participant.hpp"

namespace rotorship::cfd::coupled {

class CfdExchange {
 public:
  /// Collective. @post rank 0 has joined the exchange (session checked, hello
  /// exchanged); throws on every rank if it could not.
  CfdExchange(const parallel::Communicator& comm, const std::filesystem::path& exchange_dir,
              protocol::ParticipantOptions options);
  ~CfdExchange();

  /// Collective: the trim loads (flag 2), on every rank.
  protocol::LoadsMessage receive_trim();
  /// Collective: the loads of coupling step n, on every rank.
  protocol::LoadsMessage receive_loads(std::int64_t step);
  /// Rank 0 sends (other ranks pass the same message and do nothing). Collective
  /// so that a failure to send stops every rank.
  void send_velocities(const protocol::VelocitiesMessage& velocities);
  /// Writes exit.cfd on rank 0; idempotent.
  void finish(protocol::ExitStatus status, const std::string& reason);

  const std::string& run_id() const { return m_run; }

 private:
  protocol::LoadsMessage receive(bool trim, std::int64_t step);
  /// Broadcasts rank 0's error text (empty: none) and throws it everywhere.
  void propagate(std::string error) const;

  const parallel::Communicator& m_comm;
  std::unique_ptr<protocol::Participant> m_participant;  ///< rank 0 only
  std::string m_run;
};

}  // namespace rotorship::cfd::coupled
