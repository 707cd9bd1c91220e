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
    for (std::int64_t n = 0; n < steps; ++n) {
      const rp::LoadsMessage m = p.receive_loads(n);
      const auto& main = m.rotors.at(0);
      double fz = 0;
      for (const auto& s : main.segments) fz += s.force[2];
      if (m.sample_points.size() != 44 || !(fz > 0.9 * main.thrust && fz < 1.1 * main.thrust)) {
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
    p.finish(rp::ExitStatus::ok, "fake CFD done");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fake_cfd_peer: %s\n", e.what());
    return 1;
  }
}
