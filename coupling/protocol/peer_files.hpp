#pragma once
// The per-side records of the exchange directory (text records, see
// text_record.hpp): hello.<side> (who joined), alive.<side> (a counter kept
// fresh by a background thread), exit.<side> (how and why a side stopped).

#include <cstdint>
#include <string>

#include "coupling/protocol/side.hpp"

namespace rotorship::protocol {

/// Marks "no step yet" in alive/exit records and PeerError::last_step().
inline constexpr std::int64_t k_no_step = INT64_MIN;

struct HelloRecord {
  Side side = Side::cfd;
  std::string run;
  int protocol_version = 0;
  std::string host;
  long pid = 0;
  std::int64_t restart_step = 0;
  std::string parent_run;
};

struct AliveRecord {
  Side side = Side::cfd;
  std::string run;
  std::uint64_t counter = 0;
  std::string host;
  long pid = 0;
  std::int64_t step = k_no_step;  ///< last step this side sent or received
};

enum class ExitStatus { ok, error, signal };

std::string_view to_string(ExitStatus status);

struct ExitRecord {
  Side side = Side::cfd;
  std::string run;
  ExitStatus status = ExitStatus::ok;
  std::string host;
  long pid = 0;
  std::int64_t step = k_no_step;
  std::string reason;
};

std::string file_name_hello(Side side);  ///< "hello.<side>"
std::string file_name_alive(Side side);  ///< "alive.<side>"
std::string file_name_exit(Side side);   ///< "exit.<side>"
std::string file_name_flag(Side side);   ///< "<side>.flag"

std::string format_hello(const HelloRecord& r);
std::string format_alive(const AliveRecord& r);
std::string format_exit(const ExitRecord& r);

/// Parsers throw ProtocolError naming `file` for a malformed record.
HelloRecord parse_hello(const std::string& text, const std::string& file);
AliveRecord parse_alive(const std::string& text, const std::string& file);
ExitRecord parse_exit(const std::string& text, const std::string& file);

/// "step 17", "trim (step -1)" or "no step yet".
std::string describe_step(std::int64_t step);

}  // namespace rotorship::protocol
