// SPDX-License-Identifier: MIT
// The MAVLink checksum: CRC-16/MCRF4XX (the "X.25" CRC of the MAVLink documentation), poly 0x1021
// reflected, seed 0xFFFF, no final xor; check value for "123456789" is 0x6F91.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace bd::mav {

// Folds one byte into a running CRC.
std::uint16_t crcAccumulate(std::uint8_t byte, std::uint16_t crc);
// The CRC of bytes, continuing from crc (0xFFFF starts a new one).
std::uint16_t crcX25(std::span<const std::uint8_t> bytes, std::uint16_t crc = 0xFFFF);
std::uint16_t crcX25(std::string_view text, std::uint16_t crc = 0xFFFF);

}  // namespace bd::mav
