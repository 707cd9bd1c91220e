#include "probe_recorder.hpp"

#include <stdexcept>

namespace rotorship::cfd::io {

ProbeRecorder::ProbeRecorder(std::vector<Probe> probes, const std::filesystem::path& file, bool is_root, bool append)
    : m_probes(std::move(probes)) {
  for (const auto& p : m_probes) m_points.push_back(p.position);
  if (!is_root || m_probes.empty()) return;
  const bool fresh = !append || !std::filesystem::exists(file);
  m_out.open(file, fresh ? std::ios::out : std::ios::app);
  if (!m_out) throw std::runtime_error("probes: cannot write " + file.string());
  m_out.precision(10);
  if (fresh) {
    m_out << "step,time_s";
    for (const auto& p : m_probes)
      m_out << ',' << p.name << "_u_mps," << p.name << "_v_mps," << p.name << "_w_mps," << p.name << "_p_Pa";
    m_out << '\n';
  }
}

void ProbeRecorder::record(const flow::EulerSolver& s, const sample::PointSampler& sampler) {
  if (m_probes.empty()) return;
  const auto w = sampler.sample(s, m_points, sample::PointSampler::Outside::error, "probe");
  if (!m_out.is_open()) return;
  m_out << s.step_count() << ',' << s.time();
  for (const auto& q : w) m_out << ',' << q[1] << ',' << q[2] << ',' << q[3] << ',' << q[4];
  m_out << '\n';
  m_out.flush();
}

}  // namespace rotorship::cfd::io
