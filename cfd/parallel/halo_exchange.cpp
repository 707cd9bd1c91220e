#include "halo_exchange.hpp"

#include <stdexcept>

namespace rotorship::cfd::parallel {

HaloExchange::HaloExchange(const Communicator* comm, std::vector<Neighbour> neighbours)
    : m_comm(comm), m_neighbours(std::move(neighbours)), m_send_buffers(m_neighbours.size()) {}

void HaloExchange::begin(double* data, int stride, int tag) {
  if (!m_requests.empty()) throw std::logic_error("HaloExchange::begin: previous exchange not ended");
  if (m_neighbours.empty()) return;
  m_requests.reserve(2 * m_neighbours.size());
  for (const Neighbour& n : m_neighbours)
    m_requests.push_back(m_comm->irecv(data + static_cast<std::size_t>(n.recv_first) * stride,
                                       n.recv_count * stride, n.rank, tag));
  for (std::size_t i = 0; i < m_neighbours.size(); ++i) {
    const Neighbour& n = m_neighbours[i];
    std::vector<double>& buf = m_send_buffers[i];
    buf.resize(n.send_cells.size() * static_cast<std::size_t>(stride));
    double* out = buf.data();
    for (std::int32_t c : n.send_cells) {
      const double* in = data + static_cast<std::size_t>(c) * stride;
      for (int q = 0; q < stride; ++q) *out++ = in[q];
    }
    m_requests.push_back(m_comm->isend(buf.data(), static_cast<int>(buf.size()), n.rank, tag));
  }
}

void HaloExchange::end() {
  m_comm->wait_all(m_requests);
  m_requests.clear();
}

std::size_t HaloExchange::bytes() const {
  std::size_t b = 0;
  for (const auto& n : m_neighbours) b += n.send_cells.capacity() * sizeof(std::int32_t);
  for (const auto& s : m_send_buffers) b += s.capacity() * sizeof(double);
  return b;
}

}  // namespace rotorship::cfd::parallel
