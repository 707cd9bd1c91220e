#include "coupling/protocol/crc32.hpp"

#include <array>
#include <bit>
#include <cstring>

namespace rotorship::protocol {
namespace {

using Tables = std::array<std::array<std::uint32_t, 256>, 8>;

// tables[0] is the classic byte-wise table; tables[k][b] is the CRC of byte b
// followed by k zero bytes, which lets eight input bytes be folded at once.
constexpr Tables make_tables() {
  Tables t{};
  for (std::uint32_t b = 0; b < 256; ++b) {
    std::uint32_t c = b;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? (c >> 1) ^ 0xEDB88320u : (c >> 1);
    t[0][b] = c;
  }
  for (std::uint32_t b = 0; b < 256; ++b)
    for (std::size_t k = 1; k < 8; ++k) t[k][b] = (t[k - 1][b] >> 8) ^ t[0][t[k - 1][b] & 0xFFu];
  return t;
}

constexpr Tables k_tables = make_tables();

}  // namespace

void Crc32::update(const void* data, std::size_t size) {
  const auto* p = static_cast<const unsigned char*>(data);
  std::uint32_t c = m_state;
  // Slice-by-8 assumes the bytes are read little-endian into the two words.
  static_assert(std::endian::native == std::endian::little, "slice-by-8 CRC written for little-endian hosts");
  while (size >= 8) {
    std::uint32_t lo = 0;
    std::uint32_t hi = 0;
    std::memcpy(&lo, p, 4);
    std::memcpy(&hi, p + 4, 4);
    lo ^= c;
    c = k_tables[7][lo & 0xFFu] ^ k_tables[6][(lo >> 8) & 0xFFu] ^ k_tables[5][(lo >> 16) & 0xFFu] ^
        k_tables[4][lo >> 24] ^ k_tables[3][hi & 0xFFu] ^ k_tables[2][(hi >> 8) & 0xFFu] ^
        k_tables[1][(hi >> 16) & 0xFFu] ^ k_tables[0][hi >> 24];
    p += 8;
    size -= 8;
  }
  while (size-- > 0) c = (c >> 8) ^ k_tables[0][(c ^ *p++) & 0xFFu];
  m_state = c;
}

std::uint32_t crc32(const void* data, std::size_t size) {
  Crc32 c;
  c.update(data, size);
  return c.value();
}

}  // namespace rotorship::protocol
