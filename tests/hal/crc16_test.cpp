// CRC-16/CCITT-FALSE: the catalogue check value, and the table against the bitwise reference.
#include "stride/hal/c3024/crc16.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

namespace stride::hal::c3024 {
namespace {

TEST(Crc16, CatalogueCheckValue) {
  const char* check = "123456789";  // CRC catalogue: CRC-16/CCITT-FALSE check = 0x29B1
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(check);
  EXPECT_EQ(crc16(bytes, std::strlen(check)), 0x29B1);
  EXPECT_EQ(crc16_bitwise(bytes, std::strlen(check)), 0x29B1);
}

TEST(Crc16, EmptyInputIsTheInitialValue) { EXPECT_EQ(crc16(nullptr, 0), 0xFFFF); }

TEST(Crc16, TableMatchesBitwiseReferenceOnRandomData) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<std::uint8_t> data(rng() % 130);
    for (auto& b : data) b = static_cast<std::uint8_t>(rng());
    ASSERT_EQ(crc16(data.data(), data.size()), crc16_bitwise(data.data(), data.size()));
  }
}

TEST(Crc16, UpdateInPiecesEqualsWhole) {
  const std::uint8_t data[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  const std::uint16_t part = crc16_update(kCrc16Init, data, 4);
  EXPECT_EQ(crc16_update(part, data + 4, 6), crc16(data, 10));
}

}  // namespace
}  // namespace stride::hal::c3024
