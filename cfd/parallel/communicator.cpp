#include "communicator.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace rotorship::cfd::parallel {
namespace {

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw std::runtime_error(std::string("MPI call failed: ") + what);
}

// Largest chunk one MPI call moves (counts are int).
constexpr std::int64_t k_chunk = std::int64_t{1} << 30;

}  // namespace

Communicator::Communicator(MPI_Comm comm) : m_comm(comm) {
  check(MPI_Comm_rank(comm, &m_rank), "MPI_Comm_rank");
  check(MPI_Comm_size(comm, &m_size), "MPI_Comm_size");
}

void Communicator::barrier() const { check(MPI_Barrier(m_comm), "MPI_Barrier"); }

void Communicator::sum_in_rank_order(std::span<double> values) const {
  if (m_size == 1 || values.empty()) return;
  const std::vector<double> all = all_gather(values);
  const std::size_t n = values.size();
  for (std::size_t i = 0; i < n; ++i) {
    double s = 0.0;
    for (int r = 0; r < m_size; ++r) s += all[static_cast<std::size_t>(r) * n + i];
    values[i] = s;
  }
}

double Communicator::sum_in_rank_order(double value) const {
  sum_in_rank_order(std::span<double>(&value, 1));
  return value;
}

double Communicator::min(double value) const {
  double out = value;
  check(MPI_Allreduce(&value, &out, 1, MPI_DOUBLE, MPI_MIN, m_comm), "MPI_Allreduce(min)");
  return out;
}

double Communicator::max(double value) const {
  double out = value;
  check(MPI_Allreduce(&value, &out, 1, MPI_DOUBLE, MPI_MAX, m_comm), "MPI_Allreduce(max)");
  return out;
}

std::int64_t Communicator::sum(std::int64_t value) const {
  std::int64_t out = value;
  check(MPI_Allreduce(&value, &out, 1, MPI_INT64_T, MPI_SUM, m_comm), "MPI_Allreduce(sum)");
  return out;
}

std::int64_t Communicator::max(std::int64_t value) const {
  std::int64_t out = value;
  check(MPI_Allreduce(&value, &out, 1, MPI_INT64_T, MPI_MAX, m_comm), "MPI_Allreduce(max)");
  return out;
}

int Communicator::min(int value) const {
  int out = value;
  check(MPI_Allreduce(&value, &out, 1, MPI_INT, MPI_MIN, m_comm), "MPI_Allreduce(min)");
  return out;
}

std::vector<double> Communicator::all_gather(std::span<const double> values) const {
  std::vector<double> all(values.size() * static_cast<std::size_t>(m_size));
  check(MPI_Allgather(values.data(), static_cast<int>(values.size()), MPI_DOUBLE, all.data(),
                      static_cast<int>(values.size()), MPI_DOUBLE, m_comm),
        "MPI_Allgather");
  return all;
}

std::vector<std::int64_t> Communicator::all_gather(std::int64_t value) const {
  std::vector<std::int64_t> all(static_cast<std::size_t>(m_size));
  check(MPI_Allgather(&value, 1, MPI_INT64_T, all.data(), 1, MPI_INT64_T, m_comm), "MPI_Allgather");
  return all;
}

void Communicator::broadcast(std::span<double> values, int root) const {
  check(MPI_Bcast(values.data(), static_cast<int>(values.size()), MPI_DOUBLE, root, m_comm), "MPI_Bcast");
}

void Communicator::broadcast(std::span<std::int64_t> values, int root) const {
  check(MPI_Bcast(values.data(), static_cast<int>(values.size()), MPI_INT64_T, root, m_comm), "MPI_Bcast");
}

void Communicator::broadcast(std::string& text, int root) const {
  std::int64_t n = static_cast<std::int64_t>(text.size());
  broadcast(std::span<std::int64_t>(&n, 1), root);
  text.resize(static_cast<std::size_t>(n));
  if (n > 0) check(MPI_Bcast(text.data(), static_cast<int>(n), MPI_CHAR, root, m_comm), "MPI_Bcast");
}

void Communicator::send_bytes(const void* data, std::int64_t bytes, int dest, int tag) const {
  check(MPI_Send(&bytes, 1, MPI_INT64_T, dest, tag, m_comm), "MPI_Send(size)");
  const char* p = static_cast<const char*>(data);
  for (std::int64_t off = 0; off < bytes; off += k_chunk) {
    const int n = static_cast<int>(std::min(k_chunk, bytes - off));
    check(MPI_Send(p + off, n, MPI_BYTE, dest, tag, m_comm), "MPI_Send");
  }
}

std::vector<char> Communicator::receive_bytes(int source, int tag) const {
  std::int64_t bytes = 0;
  check(MPI_Recv(&bytes, 1, MPI_INT64_T, source, tag, m_comm, MPI_STATUS_IGNORE), "MPI_Recv(size)");
  std::vector<char> out(static_cast<std::size_t>(bytes));
  for (std::int64_t off = 0; off < bytes; off += k_chunk) {
    const int n = static_cast<int>(std::min(k_chunk, bytes - off));
    check(MPI_Recv(out.data() + off, n, MPI_BYTE, source, tag, m_comm, MPI_STATUS_IGNORE), "MPI_Recv");
  }
  return out;
}

Communicator::Request Communicator::isend(const double* data, int count, int dest, int tag) const {
  Request r;
  check(MPI_Isend(data, count, MPI_DOUBLE, dest, tag, m_comm, &r), "MPI_Isend");
  return r;
}

Communicator::Request Communicator::irecv(double* data, int count, int source, int tag) const {
  Request r;
  check(MPI_Irecv(data, count, MPI_DOUBLE, source, tag, m_comm, &r), "MPI_Irecv");
  return r;
}

void Communicator::wait_all(std::span<Request> requests) const {
  if (requests.empty()) return;
  check(MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE), "MPI_Waitall");
}

std::vector<double> Communicator::gather_to_root(std::span<const double> values) const {
  int n = static_cast<int>(values.size());
  std::vector<int> counts(static_cast<std::size_t>(m_size));
  check(MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, m_comm), "MPI_Gather");
  std::vector<int> displs(static_cast<std::size_t>(m_size), 0);
  std::vector<double> out;
  if (m_rank == 0) {
    int total = 0;
    for (int r = 0; r < m_size; ++r) {
      displs[r] = total;
      total += counts[r];
    }
    out.resize(static_cast<std::size_t>(total));
  }
  check(MPI_Gatherv(values.data(), n, MPI_DOUBLE, out.data(), counts.data(), displs.data(), MPI_DOUBLE, 0,
                    m_comm),
        "MPI_Gatherv");
  return out;
}

}  // namespace rotorship::cfd::parallel
