#pragma once
// Constants of the airwake file layout shared by writer and reader (FORMAT.md).

#include <cstddef>
#include <string_view>

namespace rotorship::airwake::format {

inline constexpr std::size_t k_header_size = 512;  ///< bytes of text header, space-padded, last byte '\n'
inline constexpr std::size_t k_footer_size = 16;   ///< uint64 value count, uint32 CRC-32, "END\n"
inline constexpr std::string_view k_magic = "rotorship-airwake v1";
inline constexpr std::string_view k_footer_magic = "END\n";

}  // namespace rotorship::airwake::format
