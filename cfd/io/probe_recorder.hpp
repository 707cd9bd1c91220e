#pragma once
// Probe time histories: the state at fixed points, one CSV row per call
// (time, then u, v, w, p of each probe; SI). Rank 0 writes.

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cfd/sample/point_sampler.hpp"

namespace rotorship::cfd::io {

struct Probe {
  std::string name;
  flow::Vec3 position{};  ///< m
};

class ProbeRecorder {
 public:
  /// Rank 0 opens (appends when `append`, e.g. after a restart) file.
  ProbeRecorder(std::vector<Probe> probes, const std::filesystem::path& file, bool is_root, bool append);
  /// Collective. A probe outside the flow is an error naming it.
  void record(const flow::EulerSolver& solver, const sample::PointSampler& sampler);
  bool empty() const { return m_probes.empty(); }

 private:
  std::vector<Probe> m_probes;
  std::vector<flow::Vec3> m_points;
  std::ofstream m_out;
};

}  // namespace rotorship::cfd::io
