#include "cfd/coupled/cfd_exchange.hpp"

#include <stdexcept>

#include "coupling/protocol/atomic_file.hpp"
#include "coupling/protocol/data_file.hpp"
#include "coupling/protocol/errors.hpp"
#include "coupling/protocol/host.hpp"
#include "coupling/protocol/peer_files.hpp"

namespace rotorship::cfd::coupled {

namespace {

// A CFD that fails to join (a session for another case, a bad directory)
// leaves its exit file so that the flight simulation, already waiting for
// its hello, stops at once with the reason instead of after its start-up
// timeout. Not when another CFD has joined: that one is alive.
void report_failed_start(const std::filesystem::path& dir, const std::string& why,
                         const protocol::ParticipantOptions& options) {
  try {
    // Not into a directory others may write (the refusal itself may be why).
    const protocol::ExchangeAccess access = protocol::ExchangeAccess::from_shared_group(options.shared_group);
    access.check_directory(dir);
    if (std::filesystem::exists(dir / protocol::file_name_hello(protocol::Side::cfd)) ||
        std::filesystem::exists(dir / protocol::file_name_exit(protocol::Side::cfd)))
      return;
    protocol::ExitRecord r;
    r.side = protocol::Side::cfd;
    r.run = protocol::read_session(dir, access).run;
    r.status = protocol::ExitStatus::error;
    r.host = protocol::host_name();
    r.pid = protocol::process_id();
    r.reason = "start-up failed: " + why;
    protocol::write_file_atomic(dir, protocol::file_name_exit(protocol::Side::cfd), protocol::format_exit(r), access);
  } catch (const std::exception&) {
    // No readable session (or a directory others may write): nobody can be
    // waiting on it, or nothing should be written there.
  }
}

}  // namespace

CfdExchange::CfdExchange(const parallel::Communicator& comm, const std::filesystem::path& exchange_dir,
                         protocol::ParticipantOptions options)
    : m_comm(comm) {
  std::string error;
  if (comm.is_root()) {
    try {
      // Rank 0 alone writes exit.cfd; other ranks must not install handlers.
      m_participant = std::make_unique<protocol::Participant>(protocol::Side::cfd, exchange_dir, options);
      m_run = m_participant->session().run;
    } catch (const std::exception& e) {
      error = e.what();
      report_failed_start(exchange_dir, error, options);
    }
  }
  propagate(error);
  m_comm.broadcast(m_run, 0);
}

CfdExchange::~CfdExchange() = default;

void CfdExchange::propagate(std::string error) const {
  m_comm.broadcast(error, 0);
  if (!error.empty()) throw std::runtime_error(error);
}

protocol::LoadsMessage CfdExchange::receive(bool trim, std::int64_t step) {
  std::string bytes;
  std::string error;
  protocol::LoadsMessage message;
  if (m_comm.is_root()) {
    try {
      message = trim ? m_participant->receive_trim() : m_participant->receive_loads(step);
      bytes = protocol::encode_loads(message, trim ? protocol::DataKind::trim : protocol::DataKind::loads, m_run);
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  propagate(error);
  m_comm.broadcast(bytes, 0);
  if (!m_comm.is_root())
    message = protocol::decode_loads(bytes, trim ? protocol::DataKind::trim : protocol::DataKind::loads, m_run,
                                     trim ? -1 : step, "broadcast of loads.dat");
  return message;
}

protocol::LoadsMessage CfdExchange::receive_trim() { return receive(true, -1); }

protocol::LoadsMessage CfdExchange::receive_loads(std::int64_t step) { return receive(false, step); }

void CfdExchange::send_velocities(const protocol::VelocitiesMessage& velocities) {
  std::string error;
  if (m_comm.is_root()) {
    try {
      m_participant->send_velocities(velocities);
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  propagate(error);
}

void CfdExchange::finish(protocol::ExitStatus status, const std::string& reason) {
  if (m_participant) m_participant->finish(status, reason);
}

}  // namespace rotorship::cfd::coupled
