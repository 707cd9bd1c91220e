#include "flightsim/io/sim_checkpoint.hpp"

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <stdexcept>

#include "coupling/protocol/atomic_file.hpp"
#include "coupling/protocol/crc32.hpp"
#include "coupling/protocol/output_directory.hpp"

namespace rotorship::flightsim {

namespace {

constexpr std::string_view k_kind = "rotorship-flightsim-checkpoint";

std::string hex(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%a", v);
  return b;
}

std::string list(const std::vector<double>& v) {
  std::string s = std::to_string(v.size());
  for (double x : v) s += ' ' + hex(x);
  return s;
}

[[noreturn]] void bad(const std::string& file, const std::string& what) {
  throw std::runtime_error(file + ": " + what);
}

// "<count> v0 v1 ..." with exactly count * width values.
std::vector<double> parse_list(const std::string& text, int width, const std::string& file, const std::string& key) {
  const char* p = text.c_str();
  char* end = nullptr;
  const long long n = std::strtoll(p, &end, 10);
  if (end == p || n < 0) bad(file, key + ": no count");
  std::vector<double> v;
  v.reserve(static_cast<std::size_t>(n * width));
  for (long long i = 0; i < n * width; ++i) {
    p = end;
    const double x = std::strtod(p, &end);
    if (end == p) bad(file, key + ": " + std::to_string(i) + " values of " + std::to_string(n * width));
    v.push_back(x);
  }
  for (; *end == ' '; ++end) {
  }
  if (*end != '\0') bad(file, key + ": more values than its count " + std::to_string(n));
  return v;
}

}  // namespace

std::string format_sim_checkpoint(const SimCheckpoint& c) {
  std::string s(k_kind);
  s += "\nformat_version=" + std::to_string(k_sim_checkpoint_version);
  s += "\nrun=" + c.run;
  s += "\nstep=" + std::to_string(c.step);
  s += "\ncase_hash=" + c.case_hash;
  s += "\ntime=" + hex(c.time);
  std::string reason = c.reason;
  std::replace_if(reason.begin(), reason.end(), [](char ch) { return ch == '\n' || ch == '\r'; }, ' ');
  s += "\nreason=" + reason;
  s += "\nstate=" + list(c.state);
  s += "\npilot=" + list(c.pilot);
  std::vector<double> flat;
  for (const Vec3& v : c.velocities) flat.insert(flat.end(), {v.x(), v.y(), v.z()});
  std::string vel = std::to_string(c.velocities.size());
  for (double x : flat) vel += ' ' + hex(x);
  s += "\nvelocities=" + vel;
  s += "\nhistory_bytes=" + std::to_string(c.history.size()) + "\n";
  s += c.history;
  char crc[32];
  std::snprintf(crc, sizeof crc, "crc32=%08" PRIx32 "\n", protocol::crc32(s));
  return s + crc;
}

SimCheckpoint parse_sim_checkpoint(std::string_view text, const std::string& file) {
  if (!text.starts_with(std::string(k_kind) + "\n")) bad(file, "not a rotorship-flightsim checkpoint");
  // The CRC line closes the file: a file cut short has none (or a wrong one).
  const std::size_t crc_at = text.rfind("crc32=");
  if (crc_at == std::string_view::npos || crc_at + 6 + 8 + 1 != text.size() || text[crc_at - 1] != '\n')
    bad(file, "truncated (no closing crc32 line)");
  const std::uint32_t want = static_cast<std::uint32_t>(std::strtoul(std::string(text.substr(crc_at + 6, 8)).c_str(), nullptr, 16));
  if (protocol::crc32(text.substr(0, crc_at)) != want) bad(file, "damaged (crc32 does not match its content)");
  std::map<std::string, std::string> kv;
  std::size_t pos = k_kind.size() + 1;
  SimCheckpoint c;
  for (;;) {
    const std::size_t eol = text.find('\n', pos);
    if (eol == std::string_view::npos || eol > crc_at) bad(file, "no history_bytes line");
    const std::string line(text.substr(pos, eol - pos));
    pos = eol + 1;
    const std::size_t eq = line.find('=');
    if (eq == std::string::npos) bad(file, "line '" + line + "' has no '='");
    kv[line.substr(0, eq)] = line.substr(eq + 1);
    if (line.starts_with("history_bytes=")) break;
  }
  auto get = [&](const std::string& key) -> const std::string& {
    const auto it = kv.find(key);
    if (it == kv.end()) bad(file, "no " + key);
    return it->second;
  };
  const long version = std::strtol(get("format_version").c_str(), nullptr, 10);
  if (version != k_sim_checkpoint_version)
    bad(file, "format version " + std::to_string(version) + ", this rotorship-flightsim reads version " +
                  std::to_string(k_sim_checkpoint_version));
  c.run = get("run");
  c.step = std::strtoll(get("step").c_str(), nullptr, 10);
  c.case_hash = get("case_hash");
  c.time = std::strtod(get("time").c_str(), nullptr);
  c.reason = get("reason");
  c.state = parse_list(get("state"), 1, file, "state");
  c.pilot = parse_list(get("pilot"), 1, file, "pilot");
  const std::vector<double> v = parse_list(get("velocities"), 3, file, "velocities");
  for (std::size_t i = 0; i + 2 < v.size(); i += 3) c.velocities.emplace_back(v[i], v[i + 1], v[i + 2]);
  const std::size_t n = static_cast<std::size_t>(std::strtoull(get("history_bytes").c_str(), nullptr, 10));
  if (pos + n != crc_at) bad(file, "history_bytes " + std::to_string(n) + " does not fit the file");
  c.history = std::string(text.substr(pos, n));
  return c;
}

std::filesystem::path sim_checkpoint_path(const std::filesystem::path& dir, std::int64_t step) {
  char name[40];
  std::snprintf(name, sizeof name, "step_%09lld.ckpt", static_cast<long long>(step));
  return dir / name;
}

void write_sim_checkpoint(const std::filesystem::path& dir, const SimCheckpoint& c, int keep) {
  protocol::make_output_directory(dir);
  protocol::write_file_atomic(dir, sim_checkpoint_path(dir, c.step).filename().string(), format_sim_checkpoint(c));
  std::vector<std::pair<long long, std::filesystem::path>> found;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.size() == 19 && name.starts_with("step_") && name.ends_with(".ckpt") &&
        std::atoll(name.substr(5, 9).c_str()) <= c.step)
      found.emplace_back(std::atoll(name.substr(5, 9).c_str()), e.path());
  }
  std::sort(found.begin(), found.end());
  for (std::size_t i = 0; i + static_cast<std::size_t>(std::max(keep, 1)) < found.size(); ++i) {
    std::error_code ec;
    std::filesystem::remove(found[i].second, ec);
  }
}

SimCheckpoint read_sim_checkpoint(const std::filesystem::path& file) {
  const auto text = protocol::read_file_if_exists(file);
  if (!text) throw std::runtime_error(file.string() + ": no such flight-simulation checkpoint");
  return parse_sim_checkpoint(*text, file.string());
}

}  // namespace rotorship::flightsim
