#pragma once
// Exchange of ghost-cell values with the neighbouring ranks, split into
// begin() (post receives, pack and post sends) and end() (wait), so that the
// solver computes interior work while the messages travel (after SU2's
// InitiateComms/CompleteComms). Data are per local cell, `stride` doubles each;
// ghosts of one owner rank are contiguous, both sides ordered by global id.

#include <cstdint>
#include <vector>

#include "communicator.hpp"

namespace rotorship::cfd::parallel {

class HaloExchange {
 public:
  struct Neighbour {
    int rank = 0;
    std::vector<std::int32_t> send_cells;  ///< owned local cells this neighbour needs, by global id
    std::int32_t recv_first = 0;           ///< first ghost local index received from it
    std::int32_t recv_count = 0;
  };

  HaloExchange() = default;
  HaloExchange(const Communicator* comm, std::vector<Neighbour> neighbours);

  /// Starts filling the ghost entries of data (indexed cell * stride).
  void begin(double* data, int stride, int tag);
  /// Completes the exchange started by begin().
  void end();

  const std::vector<Neighbour>& neighbours() const { return m_neighbours; }
  std::size_t bytes() const;

 private:
  const Communicator* m_comm = nullptr;
  std::vector<Neighbour> m_neighbours;
  std::vector<std::vector<double>> m_send_buffers;
  std::vector<Communicator::Request> m_requests;
};

}  // namespace rotorship::cfd::parallel
