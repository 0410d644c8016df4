// SPDX-License-Identifier: MIT
// The MAVLink 2 frame encoder (signing included) and decodeMessage (the decoder is in
// frame_decoder.cpp).
#include "planner/link/frame_codec.h"

#include <stdexcept>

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
  const std::uint8_t incompat = m_key ? kIncompatSigned : 0;
  out.insert(out.end(),
             {kMagicV2, static_cast<std::uint8_t>(length), incompat, 0, m_seq++, m_sysid, m_compid,
              static_cast<std::uint8_t>(id & 0xFF), static_cast<std::uint8_t>((id >> 8) & 0xFF),
              static_cast<std::uint8_t>((id >> 16) & 0xFF)});
  out.insert(out.end(), payload.begin(), payload.begin() + static_cast<std::ptrdiff_t>(length));
  std::uint16_t crc = crcX25(std::span(out).subspan(start + 1));
  crc = crcAccumulate(findMessageInfo(id)->crcExtra, crc);
  out.push_back(static_cast<std::uint8_t>(crc & 0xFF));
  out.push_back(static_cast<std::uint8_t>(crc >> 8));
  if (m_key) {
    const auto block =
        signatureBlock(*m_key, std::span(out).subspan(start), m_linkId, m_clock->next());
    out.insert(out.end(), block.begin(), block.end());
  }
}

void FrameEncoder::setSigning(const SigningKey& key, std::uint8_t linkId, SigningClock* clock) {
  if (clock == nullptr)
    throw std::invalid_argument("FrameEncoder::setSigning: a signing clock is required");
  m_key = key;
  m_linkId = linkId;
  m_clock = clock;
}

void FrameEncoder::clearSigning() {
  m_key.reset();
  m_clock = nullptr;
}

std::optional<Message> decodeMessage(const Frame& f) {
  if (!f.crcChecked)
    return std::nullopt;
  return unpackPayload(f.msgid, f.payload);
}

}  // namespace bd::mav
