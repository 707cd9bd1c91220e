#include "coupling/protocol/case_hash.hpp"

#include <cstdint>
#include <cstdio>

#include "coupling/protocol/atomic_file.hpp"
#include "coupling/protocol/errors.hpp"

namespace rotorship::protocol {

std::string fnv1a64_hex(std::string_view bytes) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a 64 offset basis
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

std::string case_file_hash(const std::filesystem::path& file) {
  const auto bytes = read_file_if_exists(file);
  if (!bytes) throw ProtocolError(file.string() + ": case file not found (needed for its hash)");
  return fnv1a64_hex(*bytes);
}

}  // namespace rotorship::protocol
