#pragma once
// Shared helpers of the CFD tests: MPI for a single-process Catch2 run, and a
// serial solver on a box mesh with one boundary condition per side.

#include <mpi.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cfd/bc/boundary_condition.hpp"
#include "cfd/flow/euler_solver.hpp"
#include "cfd/flow/fv_mesh.hpp"
#include "cfd/mesh/box_mesh.hpp"
#include "cfd/parallel/communicator.hpp"
#include "cfd/parallel/local_mesh.hpp"

namespace rotorship::cfd::test {

/// MPI_COMM_SELF, initialising MPI on first use (finalised at exit).
inline const parallel::Communicator& self_comm() {
  struct Session {
    Session() {
      int init = 0;
      MPI_Initialized(&init);
      if (!init) MPI_Init(nullptr, nullptr);
    }
    ~Session() {
      int fin = 0;
      MPI_Finalized(&fin);
      if (!fin) MPI_Finalize();
    }
  };
  static Session session;
  static parallel::Communicator comm(MPI_COMM_SELF);
  return comm;
}

/// A mesh, its FV geometry and a solver, kept together (the solver refers to the mesh).
struct Problem {
  flow::FvMesh mesh;
  std::unique_ptr<flow::EulerSolver> solver;
};

using BcFactory = std::function<std::unique_ptr<bc::BoundaryCondition>(const std::string& patch)>;

inline std::unique_ptr<Problem> make_problem(const mesh::TetMesh& tm, const flow::SolverParams& params,
                                             const BcFactory& make_bc, const parallel::Communicator& comm) {
  auto p = std::make_unique<Problem>();
  const parallel::LocalMesh lm = parallel::distribute_mesh(comm.is_root() ? &tm : nullptr, comm);
  p->mesh = flow::build_fv_mesh(lm, comm);
  std::vector<std::unique_ptr<bc::BoundaryCondition>> bcs;
  for (const auto& name : tm.group_names) bcs.push_back(make_bc(name));
  p->solver = std::make_unique<flow::EulerSolver>(p->mesh, comm, params, std::move(bcs));
  return p;
}

}  // namespace rotorship::cfd::test
