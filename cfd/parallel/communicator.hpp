#pragma once
// The one communicator object of the CFD: every MPI call of the solver goes
// through it (STYLE.md "MPI"). Passed by reference; no statics.
// Reductions that sum are done in a fixed rank order (gather, then add rank 0,
// 1, 2, ... on every rank) so that their result does not depend on timing.

#include <mpi.h>

#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <vector>

namespace rotorship::cfd::parallel {

class Communicator {
 public:
  using Request = MPI_Request;

  /// Wraps (does not own) an MPI communicator: MPI_COMM_WORLD, MPI_COMM_SELF.
  explicit Communicator(MPI_Comm comm);

  int rank() const { return m_rank; }
  int size() const { return m_size; }
  bool is_root() const { return m_rank == 0; }
  MPI_Comm raw() const { return m_comm; }

  void barrier() const;

  /// values[i] <- sum over ranks of values[i], summed in rank order 0, 1, ...
  void sum_in_rank_order(std::span<double> values) const;
  double sum_in_rank_order(double value) const;
  double min(double value) const;
  double max(double value) const;
  std::int64_t sum(std::int64_t value) const;
  std::int64_t max(std::int64_t value) const;
  int min(int value) const;

  /// Every rank's `value`, indexed by rank.
  std::vector<double> all_gather(std::span<const double> values) const;
  std::vector<std::int64_t> all_gather(std::int64_t value) const;

  void broadcast(std::span<double> values, int root) const;
  void broadcast(std::span<std::int64_t> values, int root) const;
  void broadcast(std::string& text, int root) const;

  // Blocking point-to-point for setup (mesh scatter).
  template <class T>
  void send(const std::vector<T>& data, int dest, int tag) const;
  template <class T>
  std::vector<T> receive(int source, int tag) const;

  // Non-blocking, for the halo exchange.
  Request isend(const double* data, int count, int dest, int tag) const;
  Request irecv(double* data, int count, int source, int tag) const;
  void wait_all(std::span<Request> requests) const;

  /// Gathers variable-length blocks on root, in rank order (output writers).
  std::vector<double> gather_to_root(std::span<const double> values) const;

 private:
  void send_bytes(const void* data, std::int64_t bytes, int dest, int tag) const;
  std::vector<char> receive_bytes(int source, int tag) const;
  MPI_Comm m_comm;
  int m_rank = 0;
  int m_size = 1;
};

template <class T>
void Communicator::send(const std::vector<T>& data, int dest, int tag) const {
  send_bytes(data.data(), static_cast<std::int64_t>(data.size() * sizeof(T)), dest, tag);
}

template <class T>
std::vector<T> Communicator::receive(int source, int tag) const {
  const std::vector<char> bytes = receive_bytes(source, tag);
  std::vector<T> out(bytes.size() / sizeof(T));
  if (!out.empty()) std::memcpy(out.data(), bytes.data(), out.size() * sizeof(T));
  return out;
}

}  // namespace rotorship::cfd::parallel
