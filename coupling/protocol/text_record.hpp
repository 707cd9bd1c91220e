#pragma once
// The small text files of the exchange (session, hello.<side>, alive.<side>,
// exit.<side>): a first line naming the record kind, then one `key=value` per
// line. Values run to the end of the line; keys are unique.
//
//   rotorship-hello
//   run=5f0c2a9e41d7b386
//   side=cfd
//   ...

#include <cstdint>
#include <map>
#include <string>
#include <string_view>

namespace rotorship::protocol {

class TextRecord {
 public:
  explicit TextRecord(std::string kind) : m_kind(std::move(kind)) {}

  /// Parses `text` read from `file`; throws ProtocolError naming the file and
  /// the line if the first line is not `kind`, a line has no '=', or a key repeats.
  static TextRecord parse(std::string_view text, std::string_view kind, const std::string& file);

  TextRecord& set(const std::string& key, std::string value);
  TextRecord& set(const std::string& key, std::int64_t value) { return set(key, std::to_string(value)); }
  /// Written with 17 significant digits, so it reads back bit for bit.
  TextRecord& set_real(const std::string& key, double value);

  bool has(const std::string& key) const { return m_values.count(key) != 0; }
  /// The value of `key`; throws ProtocolError naming the file and key if absent.
  const std::string& text(const std::string& key) const;
  std::int64_t integer(const std::string& key) const;
  double real(const std::string& key) const;

  std::string to_string() const;

 private:
  std::string m_kind;
  std::string m_file;
  std::map<std::string, std::string> m_values;
};

/// Replaces newlines and other control characters by spaces (a value must fit on one line).
std::string one_line(std::string_view text);

}  // namespace rotorship::protocol
