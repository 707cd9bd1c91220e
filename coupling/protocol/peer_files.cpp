#include "coupling/protocol/peer_files.hpp"

#include "coupling/protocol/errors.hpp"
#include "coupling/protocol/text_record.hpp"

namespace rotorship::protocol {
namespace {

Side parse_side(const TextRecord& r, const std::string& file) {
  try {
    return side_from_string(r.text("side"));
  } catch (const std::invalid_argument& e) {
    throw ProtocolError(file + ": " + e.what());
  }
}

std::int64_t parse_step(const TextRecord& r) {
  return r.text("step") == "none" ? k_no_step : r.integer("step");
}

std::string step_text(std::int64_t step) { return step == k_no_step ? "none" : std::to_string(step); }

}  // namespace

std::string_view to_string(ExitStatus status) {
  switch (status) {
    case ExitStatus::ok: return "ok";
    case ExitStatus::error: return "error";
    case ExitStatus::signal: return "signal";
  }
  return "?";
}

std::string file_name_hello(Side side) { return "hello." + std::string(to_string(side)); }
std::string file_name_alive(Side side) { return "alive." + std::string(to_string(side)); }
std::string file_name_exit(Side side) { return "exit." + std::string(to_string(side)); }
std::string file_name_flag(Side side) { return std::string(to_string(side)) + ".flag"; }

std::string format_hello(const HelloRecord& h) {
  TextRecord r("rotorship-hello");
  r.set("side", std::string(to_string(h.side)))
      .set("run", h.run)
      .set("protocol_version", std::int64_t{h.protocol_version})
      .set("host", h.host)
      .set("pid", std::int64_t{h.pid})
      .set("restart_step", h.restart_step)
      .set("parent_run", h.parent_run);
  return r.to_string();
}

std::string format_alive(const AliveRecord& a) {
  TextRecord r("rotorship-alive");
  r.set("side", std::string(to_string(a.side)))
      .set("run", a.run)
      .set("counter", std::to_string(a.counter))
      .set("host", a.host)
      .set("pid", std::int64_t{a.pid})
      .set("step", step_text(a.step));
  return r.to_string();
}

std::string format_exit(const ExitRecord& e) {
  TextRecord r("rotorship-exit");
  r.set("side", std::string(to_string(e.side)))
      .set("run", e.run)
      .set("status", std::string(to_string(e.status)))
      .set("host", e.host)
      .set("pid", std::int64_t{e.pid})
      .set("step", step_text(e.step))
      .set("reason", e.reason);
  return r.to_string();
}

HelloRecord parse_hello(const std::string& text, const std::string& file) {
  const TextRecord r = TextRecord::parse(text, "rotorship-hello", file);
  HelloRecord h;
  h.side = parse_side(r, file);
  h.run = r.text("run");
  h.protocol_version = static_cast<int>(r.integer("protocol_version"));
  h.host = r.text("host");
  h.pid = static_cast<long>(r.integer("pid"));
  h.restart_step = r.integer("restart_step");
  h.parent_run = r.text("parent_run");
  return h;
}

AliveRecord parse_alive(const std::string& text, const std::string& file) {
  const TextRecord r = TextRecord::parse(text, "rotorship-alive", file);
  AliveRecord a;
  a.side = parse_side(r, file);
  a.run = r.text("run");
  a.counter = static_cast<std::uint64_t>(r.integer("counter"));
  a.host = r.text("host");
  a.pid = static_cast<long>(r.integer("pid"));
  a.step = parse_step(r);
  return a;
}

ExitRecord parse_exit(const std::string& text, const std::string& file) {
  const TextRecord r = TextRecord::parse(text, "rotorship-exit", file);
  ExitRecord e;
  e.side = parse_side(r, file);
  e.run = r.text("run");
  const std::string& status = r.text("status");
  if (status == "ok") e.status = ExitStatus::ok;
  else if (status == "error") e.status = ExitStatus::error;
  else if (status == "signal") e.status = ExitStatus::signal;
  else throw ProtocolError(file + ": status '" + status + "' is not ok, error or signal");
  e.host = r.text("host");
  e.pid = static_cast<long>(r.integer("pid"));
  e.step = parse_step(r);
  e.reason = r.text("reason");
  return e;
}

std::string describe_step(std::int64_t step) {
  if (step == k_no_step) return "no step yet";
  if (step == -1) return "trim (step -1)";
  return "step " + std::to_string(step);
}

}  // namespace rotorship::protocol
