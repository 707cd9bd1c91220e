#pragma once
// The outputs of a rotorship-cfd run on one schedule: VTU snapshots, plane
// slices, probes, checkpoints (each every its cfd.output interval) and the
// frames of the one-way airwake database (cfd.airwake_database, whose frames
// are evenly spaced: the time loop cuts its steps to land on them). The time
// loop calls write_due() after each step or segment, write_final() at the
// end, write_failure_checkpoint() when a step fails.

#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "cfd/app/case_setup.hpp"
#include "cfd/flow/euler_solver.hpp"
#include "cfd/io/probe_recorder.hpp"
#include "cfd/io/step_checkpoint.hpp"
#include "cfd/sample/point_sampler.hpp"

namespace rotorship::airwake {
class AirwakeWriter;
}

namespace rotorship::cfd::app {

class OutputScheduler {
 public:
  /// `airwake`: the database lattice, or none. After a restart, outputs due at
  /// the restart time are not written again and probes.csv is appended to.
  OutputScheduler(flow::EulerSolver& solver, const sample::PointSampler& sampler, const OutputSettings& settings,
                  const std::optional<AirwakeLattice>& airwake, const std::filesystem::path& out, bool restarted);
  ~OutputScheduler();

  /// The next time a step must land on (the next airwake frame), or +inf.
  double landing_time() const { return m_t_frame; }
  /// Collective. Whatever is due at the solver's time.
  void write_due();
  /// Collective. The final checkpoint, every output once more, the airwake database closed.
  void write_final();
  /// Collective. The solver's state to <out>/checkpoint_failure; returns that directory.
  std::filesystem::path write_failure_checkpoint();
  /// Collective. A two-way run's checkpoint of a coupling step under
  /// <out>/checkpoints (cfd/io/step_checkpoint.hpp), with this schedule and
  /// probes.csv as they are now; returns its directory.
  std::filesystem::path write_step_checkpoint(io::StepCheckpointInfo stamp);
  /// A resumed run: the schedule and snapshot collection as the checkpoint
  /// `from` had them (so nothing is written twice or skipped).
  void restore_schedule(const io::StepCheckpointInfo& from);

 private:
  void write_fields(bool force);
  void write_airwake_frame();

  flow::EulerSolver& m_solver;
  const sample::PointSampler& m_sampler;
  const OutputSettings& m_settings;
  std::filesystem::path m_out;
  io::ProbeRecorder m_probes;
  double m_t_snap = 0.0, m_t_slice = 0.0, m_t_probe = 0.0, m_t_ckpt = 0.0;  ///< s, next due
  std::vector<std::pair<double, std::filesystem::path>> m_snapshots;
  // The one-way airwake database.
  std::optional<AirwakeLattice> m_airwake;
  std::vector<flow::Vec3> m_lattice_points;
  std::unique_ptr<airwake::AirwakeWriter> m_airwake_writer;  ///< rank 0 only
  double m_t_frame = std::numeric_limits<double>::infinity();
};

}  // namespace rotorship::cfd::app
