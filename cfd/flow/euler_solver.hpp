#pragma once
// Cell-centred finite-volume Euler solver on tetrahedra (paper eqs. 1-3,
// inviscid), second order in space (least-squares gradients of the primitive
// variables, Venkatakrishnan limiter, switchable), SSP Runge-Kutta in time
// (SSP-RK3 or the four-stage SSP(4,3): cfd/time/ssp_rk_scheme.hpp) with a
// global time step (fixed, or from a CFL number), AUSM+-up fluxes, momentum
// sources f (N/m^3) with their work f.u in the energy equation.
//
// Semi-discrete form for cell c:  V_c dU_c/dt = -sum_faces F-hat A + V_c S_c,
// S = (0, f, f.u). The CFL number is dt max_c (sum_faces s_f A_f) / (2 V_c),
// s_f the numerical flux's max wave speed; CFL 1 is h/(3(|u|+a)) on a cube.

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "cfd/bc/boundary_condition.hpp"
#include "cfd/flow/fv_mesh.hpp"
#include "cfd/flow/gas.hpp"
#include "cfd/flux/ausm_up.hpp"
#include "cfd/parallel/communicator.hpp"
#include "cfd/source/momentum_source.hpp"
#include "cfd/time/ssp_rk_scheme.hpp"
#include "cfd/time/wall_profile.hpp"

namespace rotorship::cfd::flow {

using Gradient = std::array<double, 15>;  ///< d(rho,u,v,w,p)/d(x,y,z), [var*3 + dir]

struct SolverParams {
  Gas gas;
  flux::AusmUpParams flux;
  bool second_order = true;
  bool limiter = true;
  double venkat_k = 5.0;  ///< Venkatakrishnan K: eps^2 = K^3 (V_c / L^3) ref^2 per variable
  double limiter_length = 1.0;  ///< L (m), the length h = V^(1/3) is measured in
  double cfl = 0.8;       ///< used when fixed_dt <= 0
  double fixed_dt = 0.0;  ///< s; > 0 fixes the time step
  time::TimeIntegrator time_integrator = time::TimeIntegrator::ssp_rk3;  ///< cfd/time/ssp_rk_scheme.hpp
  /// Scales of the variations the limiter sees (rho, u, v, w, p); at low Mach
  /// (rho U^2 / a^2, U, U, U, rho U^2), not the free-stream values.
  Prim reference{1.0, 1.0, 1.0, 1.0, 1.0};
};

struct StepInfo {
  double dt = 0.0;
  double cfl = 0.0;
  double residual = 0.0;  ///< RMS over cells of d(rho)/dt at the step's start, kg/(m^3 s)
};

/// Density or pressure not positive: names the rank, cell, position, state.
class PositivityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class EulerSolver {
 public:
  EulerSolver(const FvMesh& mesh, const parallel::Communicator& comm, SolverParams params,
              std::vector<std::unique_ptr<bc::BoundaryCondition>> boundaries);

  void set_initial(const std::function<Prim(const Vec3&)>& state);
  void add_source(std::unique_ptr<source::MomentumSource> s) { m_sources.push_back(std::move(s)); }
  std::span<const std::unique_ptr<source::MomentumSource>> sources() const { return m_sources; }

  /// One Runge-Kutta step of dt = min(fixed or CFL step, dt_limit). Collective.
  /// Throws PositivityError; restore_previous_step() then puts back the
  /// state and clock of the failed step's start.
  StepInfo step(double dt_limit = std::numeric_limits<double>::infinity());
  void restore_previous_step();

  double time() const { return m_time; }
  std::int64_t step_count() const { return m_step; }
  void set_clock(double time, std::int64_t step) {
    m_time = time;
    m_step = step;
  }

  const FvMesh& mesh() const { return m_mesh; }
  const parallel::Communicator& comm() const { return m_comm; }
  const SolverParams& params() const { return m_params; }
  std::span<Cons> conserved() { return {m_u.data(), static_cast<std::size_t>(m_mesh.n_owned)}; }
  std::span<const Cons> conserved() const { return {m_u.data(), static_cast<std::size_t>(m_mesh.n_owned)}; }

  /// Primitive state and (limited) gradients of the current conserved state,
  /// ghosts included. Collective; call before output or sampling.
  void refresh_derived();
  std::span<const Prim> primitive() const { return m_w; }
  std::span<const Gradient> gradient() const { return m_grad; }

  /// Sum over the domain of U V (mass, momentum, energy). Collective, fixed order.
  Cons totals() const;
  /// Time integral of the flux out through the boundary and of the sources,
  /// summed over ranks: totals(t) - totals(0) = sources - outflow.
  Cons boundary_outflow() const;
  Cons source_input() const;

  std::size_t bytes() const;

  /// Wall seconds step() has spent in halo-exchange ends and collectives
  /// (mostly waiting for the other ranks), since construction: tells a
  /// synchronisation loss from a slower sweep in a parallel benchmark.
  double communication_wait_seconds() const { return m_wait_s; }

  /// The run's wall-time ledger (cfd/time/wall_profile.hpp): step() adds
  /// "cfd step" (all of it), "cfd halo and collective waits" (as
  /// communication_wait_seconds) and, per source, "source NAME forces" (update
  /// and compute_forces) and "source NAME spread"; the time loop and the modes
  /// add theirs.
  time::WallProfile& profile() { return m_profile; }
  const time::WallProfile& profile() const { return m_profile; }

  /// Each owned cell's CFL-1 step dt_c = 2 V_c / sum_f s_f A_f (s) from the
  /// wave speeds of the last step's first stage (empty before the first step):
  /// the global step is cfl * min over all ranks.
  std::vector<double> cell_stable_steps() const;

 private:
  /// f(), its wall time added to m_wait_s.
  StepInfo step_timed(double dt_limit);
  template <class F>
  void timed_wait(F&& f);
  void compute_primitive(const Cons* u);
  void boundary_ghosts_first_order(double t);
  void gradients(std::int32_t first, std::int32_t last, bool store_all);
  void first_order_states();
  void inner_face_fluxes(Cons* r);
  void halo_face_fluxes();
  void boundary_fluxes(double t);
  /// Into r, or (m_update.fused) the stage's update of U and W directly.
  void gather(std::int32_t first, std::int32_t last, Cons* r);
  /// primitive_ready: m_w of the owned cells already holds W(u).
  void residual(const Cons* u, double t, Cons* r, bool primitive_ready);
  /// The sources' force density of this stage into m_src_force (the gather
  /// adds it to the residual) and their ledger into m_source_stage.
  void apply_sources(double t);
  /// bad: the first owned cell whose state is not admissible (-1: none), wb its state.
  void check_positivity(std::int32_t bad, const Prim& wb);

  const FvMesh& m_mesh;
  const parallel::Communicator& m_comm;
  SolverParams m_params;
  flux::AusmUp m_flux;
  std::vector<std::unique_ptr<bc::BoundaryCondition>> m_bc;  ///< one per patch, in patch order
  std::vector<std::unique_ptr<source::MomentumSource>> m_sources;

  std::vector<Cons> m_u, m_u0, m_r;
  std::vector<Prim> m_w;          ///< all local cells
  std::vector<Prim> m_w_next;     ///< W of the next stage while the fused update writes it
  std::vector<Gradient> m_grad;   ///< all local cells
  /// Per owned-cell face slot (4 c + k): the reconstructed state there, then,
  /// once that face's flux is computed, the flux times the area (left to right).
  std::vector<Cons> m_slot;
  std::vector<double> m_face_speed;  ///< s_f A_f, interior then boundary faces
  std::vector<Prim> m_b_inside, m_b_ghost;
  std::vector<Cons> m_b_flux;  ///< boundary faces, out of the domain, times area
  std::vector<double> m_eps2_factor;  ///< K^3 V_c
  std::vector<double> m_inv_volume;   ///< 1 / V_c
  /// The SSP-RK3 stage's update as the gather applies it.
  struct StageUpdate {
    bool fused = false;  ///< the gather updates m_u and m_w_next rather than writing r
    bool last = false;   ///< last stage: check the state instead of storing W
    double a = 0.0, b = 0.0, dt = 0.0;
    std::int32_t bad = -1;  ///< first cell whose updated state is not admissible
    Prim wb{};
  };
  StageUpdate m_update;
  double m_dt_local = 0.0, m_r2_local = 0.0;  ///< first stage: min_c dt_c and sum_c (drho/dt)^2
  bool m_want_speed = true;           ///< store s_f A_f (wanted in the first stage, for the time step)
  bool m_have_speeds = false;
  bool m_have_sources = false;        ///< this stage's m_src_force is to be added by the gather         ///< m_face_speed holds a first stage's s_f A_f
  std::vector<Vec3> m_src_velocity, m_src_force;
  std::vector<double> m_src_density;
  Cons m_outflow_stage{}, m_outflow{};
  Cons m_source_stage{}, m_source{};
  double m_wait_s = 0.0;
  time::WallProfile m_profile;
  std::vector<std::string> m_source_timer_names;  ///< per source: "source NAME forces", "source NAME spread"
  double m_time = 0.0, m_time0 = 0.0;
  std::int64_t m_step = 0, m_step0 = 0;
};

}  // namespace rotorship::cfd::flow
