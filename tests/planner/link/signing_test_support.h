// SPDX-License-Identifier: MIT
// What the signing tests share: fixed keys, and the edits an attacker can make to a frame on the
// wire (a bit flipped, the CRC made right again, which the signature must still catch).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "planner/link/crc.h"
#include "planner/link/frame_codec.h"

namespace bd::mav::testing {

// A fixed key: byte i is (seed + 7 i) mod 256.
inline SigningKey testKey(std::uint8_t seed) {
  std::array<std::uint8_t, SigningKey::kSize> bytes{};
  for (std::size_t i = 0; i < bytes.size(); ++i)
    bytes[i] = static_cast<std::uint8_t>(seed + 7 * i);
  return SigningKey(bytes);
}

// Where frame `index` of a stream of MAVLink 2 frames (signed or not) starts.
inline std::size_t frameStart(std::span<const std::uint8_t> stream, std::size_t index) {
  std::size_t at = 0;
  for (std::size_t i = 0; i < index; ++i)
    at += kHeaderLengthV2 + stream[at + 1] + kChecksumLength +
          ((stream[at + 2] & kIncompatSigned) ? kSignatureLength : 0);
  return at;
}

// Recomputes the CRC of the MAVLink 2 frame at `at` (its signature block, if any, is left as is).
inline void resealCrc(std::vector<std::uint8_t>& stream, std::size_t at, std::uint8_t crcExtra) {
  const std::size_t crcAt = at + kHeaderLengthV2 + stream[at + 1];
  std::uint16_t crc = crcX25(std::span(stream).subspan(at + 1, crcAt - at - 1));
  crc = crcAccumulate(crcExtra, crc);
  stream[crcAt] = static_cast<std::uint8_t>(crc & 0xFF);
  stream[crcAt + 1] = static_cast<std::uint8_t>(crc >> 8);
}

// Flips bit 0 of the first payload byte of frame `index` and reseals its CRC: a forged payload
// that only the signature can tell from the real one.
inline void forgePayload(std::vector<std::uint8_t>& stream, std::size_t index) {
  const std::size_t at = frameStart(stream, index);
  stream[at + kHeaderLengthV2] ^= 0x01;
  const std::uint32_t msgid = stream[at + 7] | stream[at + 8] << 8 | stream[at + 9] << 16;
  resealCrc(stream, at, findMessageInfo(msgid)->crcExtra);
}

// Flips one bit of byte `byte` (0 = link id, 1..6 timestamp, 7..12 hash) of frame `index`'s
// signature block (not under the CRC).
inline void flipSignatureBit(std::vector<std::uint8_t>& stream, std::size_t index,
                             std::size_t byte) {
  const std::size_t at = frameStart(stream, index);
  stream[at + kHeaderLengthV2 + stream[at + 1] + kChecksumLength + byte] ^= 0x10;
}

}  // namespace bd::mav::testing
