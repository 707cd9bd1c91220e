#include "flightsim/io/history_writer.hpp"

#include <unistd.h>

#include <cstdio>
#include <stdexcept>

#include "coupling/units/units.hpp"

namespace rotorship::flightsim {

const char* HistoryWriter::header() {
  return "time_s,north_ft,east_ft,altitude_ft,roll_deg,pitch_deg,heading_deg,lateral_cyclic_in,"
         "longitudinal_cyclic_in,collective_in,pedals_in,thrust_lbf,inflow_ratio,tail_thrust_lbf,"
         "hub_north_ft,hub_east_ft,hub_altitude_ft,ref_north_ft,ref_east_ft,ref_altitude_ft,ref_heading_deg";
}

HistoryWriter::HistoryWriter(std::filesystem::path final_path, const std::string& resume_from)
    : m_final(std::move(final_path)) {
  if (!resume_from.empty() && !resume_from.starts_with(std::string(header()) + "\n"))
    throw std::runtime_error(m_final.string() +
                             ": the checkpoint's history has another header than this program's (written by "
                             "another version of rotorship-flightsim) and cannot be continued: run the case again "
                             "from the start (tools/rotorship run CASE.yaml, without --restart)");
  std::string tmp_name(1, '.');
  tmp_name += m_final.filename().string();
  tmp_name += '.';
  tmp_name += std::to_string(::getpid());
  tmp_name += ".tmp";
  m_tmp = m_final.parent_path() / tmp_name;
  m_out.open(m_tmp);
  if (!m_out) throw std::runtime_error(m_tmp.string() + ": cannot create the history file");
  m_text = resume_from.empty() ? std::string(header()) + "\n" : resume_from;
  m_out << m_text;
}

HistoryWriter::~HistoryWriter() {
  if (!m_closed) {
    m_out.close();
    std::error_code ec;
    std::filesystem::remove(m_tmp, ec);
  }
}

void HistoryWriter::write(double t, const State& x, const StickInputs& u, const ModelOutputs& o,
                          const Waypoint& ref) {
  namespace un = rotorship::units;
  const Vec3 e = euler_angles(x);
  char line[640];
  const Vec3& hub = o.main_hub_position;
  const Vec3& r = ref.position;
  std::snprintf(line, sizeof line,
                "%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.2f,%.6f,%.2f,%.4f,%.4f,%.4f,"
                "%.4f,%.4f,%.4f,%.4f\n",
                t,
                x[idx::position] * un::per_ft, x[idx::position + 1] * un::per_ft, -x[idx::position + 2] * un::per_ft,
                e.x() * un::per_deg, e.y() * un::per_deg, e.z() * un::per_deg, u.lateral_in, u.longitudinal_in,
                u.collective_in, u.pedal_in, o.thrust / un::lbf, o.mean_inflow, o.tail_thrust / un::lbf,
                hub.x() * un::per_ft, hub.y() * un::per_ft, -hub.z() * un::per_ft, r.x() * un::per_ft,
                r.y() * un::per_ft, -r.z() * un::per_ft, ref.heading * un::per_deg);
  m_out << line;
  m_text += line;
}

void HistoryWriter::close() {
  m_out.close();
  if (!m_out) throw std::runtime_error(m_tmp.string() + ": writing the history file failed");
  std::filesystem::rename(m_tmp, m_final);
  m_closed = true;
}

}  // namespace rotorship::flightsim
