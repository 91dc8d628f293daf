#include "stride/hal/c3024/crc16.h"

#include <array>

namespace stride::hal::c3024 {
namespace {

constexpr std::uint16_t kPolynomial = 0x1021;

constexpr std::uint16_t shift_byte(std::uint16_t crc) {
  for (int bit = 0; bit < 8; ++bit) {
    crc = (crc & 0x8000u) != 0 ? static_cast<std::uint16_t>((crc << 1) ^ kPolynomial)
                               : static_cast<std::uint16_t>(crc << 1);
  }
  return crc;
}

constexpr std::array<std::uint16_t, 256> make_table() {
  std::array<std::uint16_t, 256> table{};
  for (std::size_t n = 0; n < 256; ++n) {
    table[n] = shift_byte(static_cast<std::uint16_t>(n << 8));
  }
  return table;
}

// Built by the compiler, placed in .rodata: no run-time initialisation, no guard.
constexpr std::array<std::uint16_t, 256> kTable = make_table();

}  // namespace

std::uint16_t crc16_update(std::uint16_t crc, const std::uint8_t* data, std::size_t size) {
  for (std::size_t n = 0; n < size; ++n) {
    const auto index = static_cast<std::uint8_t>((crc >> 8) ^ data[n]);
    crc = static_cast<std::uint16_t>((crc << 8) ^ kTable[index]);
  }
  return crc;
}

std::uint16_t crc16_bitwise(const std::uint8_t* data, std::size_t size) {
  std::uint16_t crc = kCrc16Init;
  for (std::size_t n = 0; n < size; ++n) {
    crc = static_cast<std::uint16_t>(crc ^ (data[n] << 8));
    crc = shift_byte(crc);
  }
  return crc;
}

}  // namespace stride::hal::c3024
