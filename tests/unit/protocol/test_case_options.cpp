// Participant options from a case file's coupling.* keys; the case hash.
#include <catch2/catch.hpp>

#include "coupling/case/common_keys.hpp"
#include "coupling/protocol/atomic_file.hpp"
#include "coupling/protocol/case_options.hpp"
#include "temp_dir.hpp"

using namespace rotorship;
using Catch::Matchers::Contains;

TEST_CASE("protocol: participant options come from coupling.peer_timeout and coupling.step, in SI", "[protocol]") {
  casefile::Schema schema;
  casefile::declare_common_keys(schema);
  const auto c = casefile::CaseFile::parse(
      "case: {name: t}\ncoupling: {mode: two-way, duration: 2 s, step: 10 ms, peer_timeout: 1.5 min}\n", "t.yaml",
      schema);
  const protocol::ParticipantOptions o = protocol::participant_options_from_case(c, 300);
  CHECK(o.peer_timeout == Approx(90.0).epsilon(1e-15));
  CHECK(o.coupling_step == Approx(0.01).epsilon(1e-15));
  CHECK(o.restart_step == 300);
}

TEST_CASE("protocol: the case hash changes with one byte of the case file", "[protocol]") {
  protocol::test::TempDir dir;
  protocol::write_file_atomic(dir.path(), "a.yaml", "case: {name: t}\n");
  protocol::write_file_atomic(dir.path(), "b.yaml", "case: {name: u}\n");
  const std::string a = protocol::case_file_hash(dir.path() / "a.yaml");
  CHECK(a.starts_with("crc32:"));
  CHECK(a.ends_with(":16"));
  CHECK(a == protocol::case_file_hash(dir.path() / "a.yaml"));
  CHECK(a != protocol::case_file_hash(dir.path() / "b.yaml"));
  CHECK_THROWS_WITH(protocol::case_file_hash(dir.path() / "none.yaml"), Contains("none.yaml: case file not found"));
}
