// SPDX-License-Identifier: MIT
#include "planner/link/crc.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "planner/optimizers/random.h"

namespace bd::mav {
namespace {

// CRC-16/MCRF4XX bit by bit (reflected polynomial 0x8408), independent of the table-free
// byte-wise formula under test.
std::uint16_t bitwiseMcrf4xx(const std::vector<std::uint8_t>& bytes) {
  std::uint16_t crc = 0xFFFF;
  for (std::uint8_t b : bytes) {
    crc ^= b;
    for (int bit = 0; bit < 8; ++bit)
      crc = (crc & 1) ? static_cast<std::uint16_t>((crc >> 1) ^ 0x8408) : crc >> 1;
  }
  return crc;
}

TEST(MavCrc, CheckValueOfTheCatalogue) {
  EXPECT_EQ(crcX25(std::string_view("123456789")), 0x6F91);
  const std::string text = "123456789";
  const std::vector<std::uint8_t> bytes(text.begin(), text.end());
  EXPECT_EQ(crcX25(bytes), 0x6F91);
}

TEST(MavCrc, EmptyInputLeavesTheSeed) {
  EXPECT_EQ(crcX25(std::span<const std::uint8_t>{}), 0xFFFF);
  EXPECT_EQ(crcX25(std::string_view(), 0x1234), 0x1234);
}

TEST(MavCrc, MatchesABitwiseReferenceOnRandomData) {
  Random random(7);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<std::uint8_t> bytes(random() % 300);
    for (auto& b : bytes)
      b = static_cast<std::uint8_t>(random());
    EXPECT_EQ(crcX25(bytes), bitwiseMcrf4xx(bytes));
  }
}

TEST(MavCrc, ContinuesAcrossChunks) {
  const std::string a = "MISSION_ITEM_INT ", b = "float param1 ";
  EXPECT_EQ(crcX25(b, crcX25(a)), crcX25(a + b));
  std::uint16_t crc = 0xFFFF;
  for (char c : a)
    crc = crcAccumulate(static_cast<std::uint8_t>(c), crc);
  EXPECT_EQ(crc, crcX25(a));
}

}  // namespace
}  // namespace bd::mav
