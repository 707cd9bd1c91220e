#include "local_mesh.hpp"

#include <algorithm>
#include <stdexcept>
#include <unordered_map>

#include "dual_graph.hpp"
#include "partition.hpp"

namespace rotorship::cfd::parallel {
namespace {

LocalMesh extract_part(const mesh::TetMesh& g, const DualGraph& dual, const std::vector<int>& part, int r) {
  LocalMesh lm;
  lm.global_cells = static_cast<std::int64_t>(g.tets.size());
  lm.group_names = g.group_names;
  const std::int64_t nc = lm.global_cells;
  std::vector<std::int64_t> ghosts;
  for (std::int64_t c = 0; c < nc; ++c) {
    if (part[c] != r) continue;
    lm.cell_gid.push_back(c);
    for (std::int64_t n : dual.neighbour[c])
      if (n >= 0 && part[n] != r) ghosts.push_back(n);
  }
  lm.n_owned = static_cast<std::int64_t>(lm.cell_gid.size());
  std::sort(ghosts.begin(), ghosts.end());
  ghosts.erase(std::unique(ghosts.begin(), ghosts.end()), ghosts.end());
  for (std::int64_t c : ghosts) {
    lm.cell_gid.push_back(c);
    lm.ghost_owner.push_back(part[c]);
  }
  std::unordered_map<std::int64_t, std::int32_t> node_local;
  auto local_node = [&](std::int64_t gnode) {
    auto [it, inserted] = node_local.try_emplace(gnode, static_cast<std::int32_t>(lm.node_gid.size()));
    if (inserted) {
      lm.node_gid.push_back(gnode);
      lm.nodes.push_back(g.nodes[gnode]);
    }
    return it->second;
  };
  for (std::int64_t c : lm.cell_gid) {
    const auto& t = g.tets[c];
    lm.tets.push_back({local_node(t[0]), local_node(t[1]), local_node(t[2]), local_node(t[3])});
  }
  for (std::size_t b = 0; b < g.boundary_faces.size(); ++b) {
    if (part[dual.boundary_cell[b]] != r) continue;
    const auto& f = g.boundary_faces[b];
    lm.boundary_faces.push_back({local_node(f[0]), local_node(f[1]), local_node(f[2])});
    lm.boundary_face_group.push_back(g.boundary_face_group[b]);
  }
  return lm;
}

template <class T, std::size_t N>
std::vector<T> flatten(const std::vector<std::array<T, N>>& v) {
  std::vector<T> out;
  out.reserve(v.size() * N);
  for (const auto& a : v) out.insert(out.end(), a.begin(), a.end());
  return out;
}

template <class T, std::size_t N>
std::vector<std::array<T, N>> unflatten(const std::vector<T>& v) {
  std::vector<std::array<T, N>> out(v.size() / N);
  for (std::size_t i = 0; i < out.size(); ++i)
    for (std::size_t k = 0; k < N; ++k) out[i][k] = v[i * N + k];
  return out;
}

std::string join_names(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += n + '\n';
  return s;
}

}  // namespace

LocalMesh distribute_mesh(const mesh::TetMesh* global, const Communicator& comm) {
  constexpr int tag = 7100;
  if (comm.is_root()) {
    if (global == nullptr) throw std::logic_error("distribute_mesh: rank 0 needs the global mesh");
    if (global->boundary_face_group.size() != global->boundary_faces.size())
      throw std::runtime_error("mesh: boundary_face_group and boundary_faces differ in length");
    const DualGraph dual = build_dual_graph(*global);
    const std::vector<int> part = partition_cells(dual, comm.size());
    for (int r = 1; r < comm.size(); ++r) {
      LocalMesh lm = extract_part(*global, dual, part, r);
      std::vector<std::int64_t> head{lm.global_cells, lm.n_owned};
      comm.send(head, r, tag);
      comm.send(lm.cell_gid, r, tag);
      comm.send(lm.ghost_owner, r, tag);
      comm.send(flatten(lm.tets), r, tag);
      comm.send(flatten(lm.nodes), r, tag);
      comm.send(lm.node_gid, r, tag);
      comm.send(flatten(lm.boundary_faces), r, tag);
      comm.send(lm.boundary_face_group, r, tag);
    }
    LocalMesh mine = extract_part(*global, dual, part, 0);
    std::string names = join_names(global->group_names);
    comm.broadcast(names, 0);
    return mine;
  }
  LocalMesh lm;
  const auto head = comm.receive<std::int64_t>(0, tag);
  lm.global_cells = head.at(0);
  lm.n_owned = head.at(1);
  lm.cell_gid = comm.receive<std::int64_t>(0, tag);
  lm.ghost_owner = comm.receive<int>(0, tag);
  lm.tets = unflatten<std::int32_t, 4>(comm.receive<std::int32_t>(0, tag));
  lm.nodes = unflatten<double, 3>(comm.receive<double>(0, tag));
  lm.node_gid = comm.receive<std::int64_t>(0, tag);
  lm.boundary_faces = unflatten<std::int32_t, 3>(comm.receive<std::int32_t>(0, tag));
  lm.boundary_face_group = comm.receive<int>(0, tag);
  std::string names;
  comm.broadcast(names, 0);
  std::size_t start = 0;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == '\n') {
      lm.group_names.push_back(names.substr(start, i - start));
      start = i + 1;
    }
  return lm;
}

}  // namespace rotorship::cfd::parallel
