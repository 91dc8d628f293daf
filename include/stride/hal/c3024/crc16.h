// CRC-16/CCITT-FALSE for the C3024 streaming link: polynomial 0x1021, initial value 0xFFFF, no
// reflection, no final XOR; check value 0x29B1 over the ASCII bytes "123456789".
#pragma once

#include <cstddef>
#include <cstdint>

namespace stride::hal::c3024 {

/// Initial register value of CRC-16/CCITT-FALSE.
inline constexpr std::uint16_t kCrc16Init = 0xFFFF;

/// Continues a CRC-16/CCITT-FALSE over `size` more bytes (table-driven, 512-byte ROM table).
std::uint16_t crc16_update(std::uint16_t crc, const std::uint8_t* data, std::size_t size);

/// CRC-16/CCITT-FALSE of `size` bytes.
inline std::uint16_t crc16(const std::uint8_t* data, std::size_t size) {
  return crc16_update(kCrc16Init, data, size);
}

/// Bitwise reference implementation (8 shifts per byte), the oracle for the table.
std::uint16_t crc16_bitwise(const std::uint8_t* data, std::size_t size);

}  // namespace stride::hal::c3024
