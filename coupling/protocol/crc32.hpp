#pragma once
// CRC-32 (ISO-HDLC / IEEE 802.3 / zlib): reflected polynomial 0xEDB88320,
// initial value 0xFFFFFFFF, final XOR 0xFFFFFFFF. Check value: CRC-32 of the
// ASCII bytes "123456789" is 0xCBF43926 (Williams, "A Painless Guide to CRC
// Error Detection Algorithms", 1993; the reveng CRC catalogue, CRC-32/ISO-HDLC).
// Table-driven, slice-by-8 (eight 256-entry tables, one per byte lane).

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace rotorship::protocol {

/// Incremental CRC-32: update() any number of times, then value().
class Crc32 {
 public:
  void update(const void* data, std::size_t size);
  void update(std::string_view bytes) { update(bytes.data(), bytes.size()); }
  /// The CRC of all bytes given so far (final XOR applied; update() may continue).
  std::uint32_t value() const { return m_state ^ 0xFFFFFFFFu; }

 private:
  std::uint32_t m_state = 0xFFFFFFFFu;
};

/// CRC-32 of one buffer.
std::uint32_t crc32(const void* data, std::size_t size);
inline std::uint32_t crc32(std::string_view bytes) { return crc32(bytes.data(), bytes.size()); }

}  // namespace rotorship::protocol
