#pragma once
// The two errors of the exchange. Every message names the file it concerns;
// a PeerError also names the peer, the last step it reported and why it is
// considered gone.

#include <cstdint>
#include <stdexcept>
#include <string>

namespace rotorship::protocol {

/// A file of the exchange directory is missing, malformed, corrupt, belongs to
/// another run, or the API was used out of order.
class ProtocolError : public std::runtime_error {
 public:
  explicit ProtocolError(const std::string& message) : std::runtime_error(message) {}
};

/// The peer stopped: it wrote its exit file, its process is gone, or its alive
/// counter did not change for peer_timeout on this side's own steady clock.
class PeerError : public ProtocolError {
 public:
  PeerError(std::string peer, std::int64_t last_step, std::string reason, const std::string& message)
      : ProtocolError(message), m_peer(std::move(peer)), m_last_step(last_step), m_reason(std::move(reason)) {}
  const std::string& peer() const { return m_peer; }
  /// The last step the peer reported in its alive or exit file (-1: trim; INT64_MIN: none seen).
  std::int64_t last_step() const { return m_last_step; }
  const std::string& reason() const { return m_reason; }

 private:
  std::string m_peer;
  std::int64_t m_last_step;
  std::string m_reason;
};

}  // namespace rotorship::protocol
