#include "cfd/io/step_checkpoint.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "cfd/io/checkpoint.hpp"
#include "coupling/protocol/atomic_file.hpp"
#include "coupling/protocol/output_directory.hpp"
#include "coupling/protocol/text_record.hpp"

namespace fs = std::filesystem;

namespace rotorship::cfd::io {

namespace {

constexpr const char* k_kind = "rotorship-cfd-checkpoint";

// step_<9 digits> -> its step, or -1.
long long step_of(const std::string& name) {
  if (name.size() != 14 || !name.starts_with("step_")) return -1;
  for (std::size_t i = 5; i < name.size(); ++i)
    if (name[i] < '0' || name[i] > '9') return -1;
  return std::atoll(name.c_str() + 5);
}

}  // namespace

fs::path step_checkpoint_dir(const fs::path& root, std::int64_t step) {
  char name[32];
  std::snprintf(name, sizeof name, "step_%09lld", static_cast<long long>(step));
  return root / name;
}

fs::path write_step_checkpoint(const flow::EulerSolver& solver, const fs::path& root, StepCheckpointInfo info,
                               const fs::path& probes, int keep) {
  const auto& comm = solver.comm();
  const fs::path final_dir = step_checkpoint_dir(root, info.step);
  const fs::path partial = final_dir.string() + ".partial";
  std::string error;
  if (comm.is_root()) {
    try {
      protocol::make_output_directory(root);
      fs::remove_all(partial);
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  comm.broadcast(error, 0);
  if (!error.empty()) throw std::runtime_error("checkpoint: " + error);
  write_checkpoint(solver, partial);  // collective; its barriers order the ranks' files before what follows
  if (comm.is_root()) {
    try {
      if (fs::exists(probes)) fs::copy_file(probes, partial / "probes.csv", fs::copy_options::overwrite_existing);
      protocol::TextRecord r(k_kind);
      r.set("format_version", std::int64_t{k_checkpoint_format})
          .set("run", info.run)
          .set("case_hash", info.case_hash)
          .set("step", info.step)
          .set("reason", info.reason)
          .set_real("coupled_t0", info.coupled_t0)
          .set_real("time", solver.time())
          .set("solver_step", solver.step_count())
          .set("ranks", std::int64_t{comm.size()})
          .set("cells", solver.mesh().global_cells)
          .set_real("next_snapshot", info.next_snapshot)
          .set_real("next_slice", info.next_slice)
          .set_real("next_probe", info.next_probe)
          .set_real("next_checkpoint", info.next_checkpoint)
          .set("snapshots", static_cast<std::int64_t>(info.snapshots.size()));
      for (std::size_t i = 0; i < info.snapshots.size(); ++i) {
        char t[40];
        std::snprintf(t, sizeof t, "%.17g ", info.snapshots[i].first);
        r.set("snapshot_" + std::to_string(i), t + info.snapshots[i].second.string());
      }
      protocol::write_file_atomic(partial, "checkpoint.txt", r.to_string());
      fs::remove_all(final_dir);
      fs::rename(partial, final_dir);
      // The older ones: the peer's latest may lag one interval behind, so keep >= 2.
      std::vector<std::pair<long long, fs::path>> found;
      for (const auto& e : fs::directory_iterator(root))
        if (const long long s = step_of(e.path().filename().string()); s >= 0 && s <= info.step && e.is_directory())
          found.emplace_back(s, e.path());
      std::sort(found.begin(), found.end());
      for (std::size_t i = 0; i + static_cast<std::size_t>(std::max(keep, 1)) < found.size(); ++i) {
        std::error_code ec;
        fs::remove_all(found[i].second, ec);
      }
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  comm.broadcast(error, 0);
  if (!error.empty()) throw std::runtime_error("checkpoint " + final_dir.string() + ": " + error);
  return final_dir;
}

StepCheckpointInfo read_step_checkpoint_info(const fs::path& dir) {
  const fs::path file = dir / "checkpoint.txt";
  const auto text = protocol::read_file_if_exists(file);
  if (!text)
    throw std::runtime_error(file.string() + ": missing: " + dir.string() +
                             " is not a complete checkpoint of a two-way run (the coupled checkpoints are "
                             "<out>/checkpoints/step_N)");
  const protocol::TextRecord r = protocol::TextRecord::parse(*text, k_kind, file.string());
  if (r.integer("format_version") != k_checkpoint_format)
    throw std::runtime_error(file.string() + ": format version " + r.text("format_version") +
                             ", this rotorship-cfd reads version " + std::to_string(k_checkpoint_format));
  StepCheckpointInfo info;
  info.run = r.text("run");
  info.case_hash = r.text("case_hash");
  info.step = r.integer("step");
  info.reason = r.text("reason");
  info.coupled_t0 = r.real("coupled_t0");
  info.time = r.real("time");
  info.solver_step = r.integer("solver_step");
  info.ranks = r.integer("ranks");
  info.cells = r.integer("cells");
  info.next_snapshot = r.real("next_snapshot");
  info.next_slice = r.real("next_slice");
  info.next_probe = r.real("next_probe");
  info.next_checkpoint = r.real("next_checkpoint");
  const std::int64_t n = r.integer("snapshots");
  for (std::int64_t i = 0; i < n; ++i) {
    const std::string& v = r.text("snapshot_" + std::to_string(i));
    const std::size_t sp = v.find(' ');
    if (sp == std::string::npos) throw std::runtime_error(file.string() + ": snapshot_" + std::to_string(i) + " malformed");
    info.snapshots.emplace_back(std::strtod(v.substr(0, sp).c_str(), nullptr), fs::path(v.substr(sp + 1)));
  }
  return info;
}

void restore_probes(const fs::path& dir, const fs::path& probes) {
  const fs::path saved = dir / "probes.csv";
  if (!fs::exists(saved)) return;
  const auto text = protocol::read_file_if_exists(saved);
  protocol::write_file_atomic(probes.parent_path(), probes.filename().string(), text.value_or(""));
}

}  // namespace rotorship::cfd::io
