#include "coupling/protocol/case_hash.hpp"

#include <cstdio>

#include "coupling/protocol/atomic_file.hpp"
#include "coupling/protocol/crc32.hpp"
#include "coupling/protocol/errors.hpp"

namespace rotorship::protocol {

std::string case_file_hash(const std::filesystem::path& file) {
  const auto bytes = read_file_if_exists(file);
  if (!bytes) throw ProtocolError(file.string() + ": case file not found (needed for its hash)");
  char text[64];
  std::snprintf(text, sizeof text, "crc32:%08x:%zu", crc32(*bytes), bytes->size());
  return text;
}

}  // namespace rotorship::protocol
