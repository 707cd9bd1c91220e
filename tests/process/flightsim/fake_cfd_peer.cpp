// A small fake CFD for the two-way test: creates the session for CASE (as the
// launcher would), joins as the CFD, and answers every step with a prescribed
// inflow field: at the blade segments a uniform downwash equal to the
// momentum-theory induced velocity of the thrust it was sent, v_i = sqrt(T/(2 rho A)),
// plus the case's (zero) wind; still air at the body points. It checks what it
// is sent: 44 sample points, segment forces on the air that sum to about the
// thrust, pushing the air down. Exit 0 if all steps were served and checked.
// usage: fake_cfd_peer CASE DIR STEPS

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "coupling/protocol/participant.hpp"
#include "coupling/protocol/session.hpp"
#include "flightsim/io/flightsim_keys.hpp"

namespace rp = rotorship::protocol;

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: fake_cfd_peer CASE DIR STEPS\n");
    return 2;
  }
  try {
    const auto cf = rotorship::casefile::CaseFile::load(argv[1], rotorship::flightsim::flightsim_schema());
    const std::int64_t steps = std::atoll(argv[3]);
    rp::SessionSpec spec;
    spec.coupling_step = cf.quantity("coupling.step");
    spec.case_hash = cf.content_hash();
    rp::create_session(argv[2], spec);
    rp::ParticipantOptions po;
    po.peer_timeout = 30;
    po.startup_timeout = 30;
    rp::Participant p(rp::Side::cfd, argv[2], po);
    const rp::LoadsMessage trim = p.receive_trim();
    if (trim.rotors.size() != 2 || trim.rotors[0].segments.size() != 40) {
      std::fprintf(stderr, "fake_cfd_peer: trim message has %zu rotors / %zu segments, expected 2 / 40\n",
                   trim.rotors.size(), trim.rotors.empty() ? 0 : trim.rotors[0].segments.size());
      return 3;
    }
    const double rho = cf.quantity("atmosphere.density");
    double ratio_min = 1e300, ratio_max = -1e300;
    for (std::int64_t n = 0; n < steps; ++n) {
      const rp::LoadsMessage m = p.receive_loads(n);
      const auto& main = m.rotors.at(0);
      double fz = 0;
      for (const auto& s : main.segments) fz += s.force[2];
      ratio_min = std::min(ratio_min, fz / main.thrust);
      ratio_max = std::max(ratio_max, fz / main.thrust);
      // The segments' force on the air, summed downwards, is the thrust times
      // the cosine of the disk's tilt from the vertical: the UH-60A's 3 deg
      // shaft tilt plus the hover trim's few degrees of flapping, so at least
      // cos 8 deg = 0.990 and at most 1 (measured 0.9984 to 0.9995); 0.001
      // above 1 leaves room for the in-plane forces of the tilted disk.
      if (m.sample_points.size() != 44 || !(fz > 0.990 * main.thrust && fz < 1.001 * main.thrust)) {
        std::fprintf(stderr, "fake_cfd_peer: step %lld: %zu sample points (expected 44), segment force on the air "
                     "down %.0f N vs thrust %.0f N\n", static_cast<long long>(n), m.sample_points.size(), fz, main.thrust);
        p.finish(rp::ExitStatus::error, "bad loads");
        return 4;
      }
      const double area = M_PI * main.radius * main.radius;
      const double vi = std::sqrt(std::max(main.thrust, 0.0) / (2 * rho * area));
      rp::VelocitiesMessage v;
      v.time = m.time + 0.01;
      v.step = n;
      for (std::size_t i = 0; i < m.sample_points.size(); ++i)
        v.velocity.push_back(i < 40 ? rp::Vec3{0.0, 0.0, vi} : rp::Vec3{0.0, 0.0, 0.0});
      p.send_velocities(v);
    }
    std::printf("fake_cfd_peer: segment force down / thrust over %lld steps: %.5f to %.5f\n",
                static_cast<long long>(steps), ratio_min, ratio_max);
    p.finish(rp::ExitStatus::ok, "fake CFD done");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fake_cfd_peer: %s\n", e.what());
    return 1;
  }
}
