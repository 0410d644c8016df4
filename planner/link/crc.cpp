// SPDX-License-Identifier: MIT
// CRC-16/MCRF4XX as the MAVLink reference implementation computes it (checksum.h, crc_accumulate).
#include "planner/link/crc.h"

namespace bd::mav {

std::uint16_t crcAccumulate(std::uint8_t byte, std::uint16_t crc) {
  std::uint8_t tmp = byte ^ static_cast<std::uint8_t>(crc & 0xFF);
  tmp ^= static_cast<std::uint8_t>(tmp << 4);
  return static_cast<std::uint16_t>((crc >> 8) ^ (tmp << 8) ^ (tmp << 3) ^ (tmp >> 4));
}

std::uint16_t crcX25(std::span<const std::uint8_t> bytes, std::uint16_t crc) {
  for (std::uint8_t b : bytes)
    crc = crcAccumulate(b, crc);
  return crc;
}

std::uint16_t crcX25(std::string_view text, std::uint16_t crc) {
  for (char c : text)
    crc = crcAccumulate(static_cast<std::uint8_t>(c), crc);
  return crc;
}

}  // namespace bd::mav
