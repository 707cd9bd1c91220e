// The rotor cases shipped in cases/hover-rotor and cases/abl-forward-flight
// read cleanly with the common, mesh and rotor keys, and their rotor is the
// documented Table 1 rotor whose standalone BEMT gives the paper's CT = 0.00387.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "cfd/mesh/mesh_keys.hpp"
#ifdef ROTORSHIP_HAVE_CFD_APP
#include "cfd/app/cfd_keys.hpp"
#endif
#include "cfd/source/actuator_disk.hpp"
#include "cfd/source/bemt.hpp"
#include "cfd/source/rotor_sources.hpp"
#include "coupling/case/case_file.hpp"
#include "coupling/case/common_keys.hpp"

using namespace rotorship;
using namespace rotorship::cfd::source;

namespace {

// rotorship-cfd's whole schema where it is built, else the parts these cases use.
casefile::Schema rotor_case_schema() {
#ifdef ROTORSHIP_HAVE_CFD_APP
  return cfd::app::cfd_schema();
#endif
  casefile::Schema s;
  casefile::declare_common_keys(s);
  cfd::mesh::declare_cfd_mesh_keys(s);
  declare_rotor_source_keys(s);
  s.section_owned_elsewhere("flightsim", "read by rotorship-flightsim");
  return s;
}

}  // namespace

TEST_CASE("rotor cases read cleanly and carry the documented Table 1 rotor", "[cases]") {
  const std::filesystem::path root = ROTORSHIP_SOURCE_DIR;
  int count = 0;
  for (const char* dir : {"cases/hover-rotor", "cases/abl-forward-flight"}) {
    for (const auto& e : std::filesystem::directory_iterator(root / dir)) {
      if (e.path().extension() != ".yaml") continue;
      INFO(e.path().string());
      const casefile::CaseFile c = casefile::CaseFile::load(e.path(), rotor_case_schema());
      const auto sources = make_rotor_sources(c);
      REQUIRE(sources.size() == 1);
      const auto* disk = dynamic_cast<const ActuatorDiskSource*>(sources[0].get());
      REQUIRE(disk != nullptr);
      BemtInput in;
      in.blade = disk->params().blade;
      in.rotor_speed = disk->params().rotor_speed;
      in.density = c.quantity("atmosphere.density");
      in.radial_stations = 200;
      CHECK(solve_bemt(in).ct == Approx(0.00387).epsilon(0.002));
      ++count;
    }
  }
  CHECK(count == 10);
}
