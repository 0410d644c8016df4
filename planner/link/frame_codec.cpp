// SPDX-License-Identifier: MIT
// The MAVLink 2 frame encoder and decodeMessage (the decoder is in frame_decoder.cpp).
#include "planner/link/frame_codec.h"

#include "planner/link/crc.h"

namespace bd::mav {

FrameEncoder::FrameEncoder(std::uint8_t sysid, std::uint8_t compid)
    : m_sysid(sysid), m_compid(compid) {}

std::vector<std::uint8_t> FrameEncoder::encode(const Message& m) {
  std::vector<std::uint8_t> out;
  encode(m, out);
  return out;
}

void FrameEncoder::encode(const Message& m, std::vector<std::uint8_t>& out) {
  const std::uint32_t id = messageId(m);
  const std::vector<std::uint8_t> payload = packPayload(m);
  std::size_t length = payload.size();
  while (length > 1 && payload[length - 1] == 0)  // MAVLink 2 truncation keeps one byte
    --length;
  const std::size_t start = out.size();
  out.insert(out.end(),
             {kMagicV2, static_cast<std::uint8_t>(length), 0, 0, m_seq++, m_sysid, m_compid,
              static_cast<std::uint8_t>(id & 0xFF), static_cast<std::uint8_t>((id >> 8) & 0xFF),
              static_cast<std::uint8_t>((id >> 16) & 0xFF)});
  out.insert(out.end(), payload.begin(), payload.begin() + static_cast<std::ptrdiff_t>(length));
  std::uint16_t crc = crcX25(std::span(out).subspan(start + 1));
  crc = crcAccumulate(findMessageInfo(id)->crcExtra, crc);
  out.push_back(static_cast<std::uint8_t>(crc & 0xFF));
  out.push_back(static_cast<std::uint8_t>(crc >> 8));
}

std::optional<Message> decodeMessage(const Frame& f) {
  if (!f.crcChecked)
    return std::nullopt;
  return unpackPayload(f.msgid, f.payload);
}

}  // namespace bd::mav
