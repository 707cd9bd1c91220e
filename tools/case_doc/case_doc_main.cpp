// rotorship-case-doc: the case-file reference, and a check of a case file
// against BOTH programs' keys at once (each program alone accepts the other's
// section unchecked).
//   rotorship-case-doc                 Markdown reference of every key
//   rotorship-case-doc --check CASE    all problems of CASE, or "valid"

#include <CLI/CLI.hpp>
#include <iostream>
#include <string>
#include <vector>

#include "cfd/mesh/geometry_file.hpp"
#include "cfd/mesh/mesh_keys.hpp"

#include "cfd/app/cfd_keys.hpp"
#include "coupling/case/case_file.hpp"
#include "coupling/case/common_keys.hpp"
#include "flightsim/io/flightsim_keys.hpp"

namespace {

rotorship::casefile::Schema whole_schema() {
  rotorship::casefile::Schema s;
  rotorship::casefile::declare_common_keys(s);
  // Each program's section is optional here: a CFD-only case has no
  // flightsim section and a flight-sim-only case no cfd section; when a
  // section is there, its required keys are.
  s.section("cfd", "read by rotorship-cfd (absent in a flight-simulation-only case)");
  s.section("flightsim", "read by rotorship-flightsim (absent in a CFD-only case)");
  rotorship::cfd::app::declare_cfd_keys(s);
  rotorship::flightsim::declare_flightsim_keys(s);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"rotorship-case-doc: case-file reference and checker"};
  std::string check;
  app.add_option("--check", check, "case file to validate against every program's keys");
  CLI11_PARSE(app, argc, argv);
  const auto schema = whole_schema();
  if (check.empty()) {
    std::cout << schema.reference_markdown();
    return 0;
  }
  try {
    const auto c = rotorship::casefile::CaseFile::load(check, schema);
    // A geometry file: opened, checked against the domain and the boundary list.
    if (c.has("cfd.geometry.file")) {
      namespace mesh = rotorship::cfd::mesh;
      std::vector<std::string> mapped;
      for (const auto& b : c.items("cfd.boundaries")) mapped.push_back(b.text("group"));
      mesh::check_case_geometry(c, mesh::mesh_spec_from_case(c), mapped);
    }
  } catch (const rotorship::casefile::CaseError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const rotorship::cfd::mesh::GeometryError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  std::cout << check << ": valid\n";
  return 0;
}
