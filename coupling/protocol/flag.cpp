#include "coupling/protocol/flag.hpp"

#include <charconv>

#include "coupling/protocol/errors.hpp"
#include "coupling/protocol/text_record.hpp"

namespace rotorship::protocol {
namespace {

const char* check_name(Check c) {
  switch (c) {
    case Check::wait: return "0 (wait)";
    case Check::ready: return "1 (ready)";
    case Check::trim: return "2 (trim)";
  }
  return "?";
}

[[noreturn]] void bad_flag(std::string_view text, const std::string& file, const std::string& why) {
  if (!text.empty() && text.back() == '\n') text.remove_suffix(1);
  std::string quoted = one_line(text.substr(0, 120));
  throw ProtocolError(file + ": cannot parse flag '" + quoted + "': " + why +
                      "; expected '<0|1|2> run=<run id> step=<integer>'");
}

}  // namespace

std::string format_flag(const Flag& flag) {
  return std::to_string(static_cast<int>(flag.check)) + " run=" + flag.run + " step=" + std::to_string(flag.step) +
         "\n";
}

Flag parse_flag(std::string_view text, const std::string& file) {
  std::string_view body = text;
  if (!body.empty() && body.back() == '\n') body.remove_suffix(1);
  if (body.find('\n') != std::string_view::npos) bad_flag(text, file, "more than one line");
  Flag flag;
  // token 1: the check parameter
  if (body.size() < 2 || body[1] != ' ' || body[0] < '0' || body[0] > '2')
    bad_flag(text, file, "first token is not 0, 1 or 2");
  flag.check = static_cast<Check>(body[0] - '0');
  body.remove_prefix(2);
  // token 2: run=<id>
  constexpr std::string_view run_key = "run=";
  if (body.substr(0, run_key.size()) != run_key) bad_flag(text, file, "second token is not run=<id>");
  body.remove_prefix(run_key.size());
  const std::size_t space = body.find(' ');
  if (space == std::string_view::npos || space == 0) bad_flag(text, file, "run id missing or no step");
  flag.run = std::string(body.substr(0, space));
  body.remove_prefix(space + 1);
  // token 3: step=<n>
  constexpr std::string_view step_key = "step=";
  if (body.substr(0, step_key.size()) != step_key) bad_flag(text, file, "third token is not step=<n>");
  body.remove_prefix(step_key.size());
  const auto [ptr, ec] = std::from_chars(body.data(), body.data() + body.size(), flag.step);
  if (body.empty() || ec != std::errc{} || ptr != body.data() + body.size())
    bad_flag(text, file, "step is not an integer");
  return flag;
}

FlagVerdict judge_flag(const Flag& flag, const std::string& run, Check expected, std::int64_t step,
                       const std::string& file) {
  if (flag.run != run)
    throw ProtocolError(file + ": flag belongs to run " + flag.run + ", this run is " + run +
                        " (a leftover of another run?)");
  if (flag.check == Check::wait) return FlagVerdict::wait;
  if (flag.check != expected)
    throw ProtocolError(file + ": check parameter is " + check_name(flag.check) + " at step " +
                        std::to_string(flag.step) + ", expected " + check_name(expected) + " for step " +
                        std::to_string(step));
  if (flag.step < step) return FlagVerdict::wait;  // an old announcement: never read as new
  if (flag.step > step)
    throw ProtocolError(file + ": flag announces step " + std::to_string(flag.step) + " while step " +
                        std::to_string(step) + " is expected: the two sides are out of step");
  return FlagVerdict::ready;
}

}  // namespace rotorship::protocol
