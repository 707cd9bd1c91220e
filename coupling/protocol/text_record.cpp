#include "coupling/protocol/text_record.hpp"

#include <charconv>
#include <cstdio>

#include "coupling/protocol/errors.hpp"

namespace rotorship::protocol {

TextRecord TextRecord::parse(std::string_view text, std::string_view kind, const std::string& file) {
  TextRecord record{std::string(kind)};
  record.m_file = file;
  std::size_t pos = 0;
  int line_number = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_number;
    if (line_number == 1) {
      if (line != kind)
        throw ProtocolError(file + ": line 1 is '" + one_line(line.substr(0, 80)) + "', expected '" +
                            std::string(kind) + "'");
      continue;
    }
    if (line.empty()) continue;
    const std::size_t eq = line.find('=');
    if (eq == std::string_view::npos || eq == 0)
      throw ProtocolError(file + ": line " + std::to_string(line_number) + " '" + one_line(line.substr(0, 80)) +
                          "' is not key=value");
    const std::string key(line.substr(0, eq));
    if (!record.m_values.emplace(key, std::string(line.substr(eq + 1))).second)
      throw ProtocolError(file + ": line " + std::to_string(line_number) + ": key '" + key + "' repeats");
  }
  if (line_number == 0) throw ProtocolError(file + ": empty, expected a '" + std::string(kind) + "' record");
  return record;
}

TextRecord& TextRecord::set(const std::string& key, std::string value) {
  m_values[key] = one_line(value);
  return *this;
}

TextRecord& TextRecord::set_real(const std::string& key, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return set(key, std::string(buffer));
}

const std::string& TextRecord::text(const std::string& key) const {
  const auto it = m_values.find(key);
  if (it == m_values.end())
    throw ProtocolError(m_file + ": '" + m_kind + "' record has no key '" + key + "'");
  return it->second;
}

std::int64_t TextRecord::integer(const std::string& key) const {
  const std::string& value = text(key);
  std::int64_t result = 0;
  const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), result);
  if (ec != std::errc{} || ptr != value.data() + value.size() || value.empty())
    throw ProtocolError(m_file + ": key '" + key + "' = '" + value + "' is not an integer");
  return result;
}

double TextRecord::real(const std::string& key) const {
  const std::string& value = text(key);
  double result = 0.0;
  const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), result);
  if (ec != std::errc{} || ptr != value.data() + value.size() || value.empty())
    throw ProtocolError(m_file + ": key '" + key + "' = '" + value + "' is not a number");
  return result;
}

std::string TextRecord::to_string() const {
  std::string out = m_kind + "\n";
  for (const auto& [key, value] : m_values) out += key + "=" + value + "\n";
  return out;
}

std::string one_line(std::string_view text) {
  std::string out(text);
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  return out;
}

}  // namespace rotorship::protocol
