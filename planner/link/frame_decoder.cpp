// SPDX-License-Identifier: MIT
// The MAVLink frame decoder: scans its buffer for a magic byte, checks the candidate frame there
// and, when it is not a frame, drops only that magic byte and scans on, so that no good frame
// hidden behind garbage is skipped. The signing policy comes after the framing: it drops whole
// frames the framing accepted, so the resynchronisation is the same with or without a key.
#include <algorithm>
#include <stdexcept>

#include "planner/link/crc.h"
#include "planner/link/frame_codec.h"

namespace bd::mav {

struct FrameDecoder::Candidate {
  enum class Kind { NeedMore, Garbage, BadCrc, V2, V1 } kind = Kind::Garbage;
  std::size_t size = 0;   // bytes the frame takes, signature included
  Frame frame;            // V2 only
  bool verified = false;  // the CRC was checked (and matched)
  bool plausible = true;  // NeedMore only: may still become a verified frame (id known, or unread)
};

namespace {

using Candidate = FrameDecoder::Candidate;
using Kind = Candidate::Kind;

constexpr std::size_t kCompactThreshold = 4096;

Candidate candidateOf(Kind kind, std::size_t size = 0) {
  Candidate c;
  c.kind = kind;
  c.size = size;
  return c;
}
Candidate needMore() {
  return candidateOf(Kind::NeedMore);
}
Candidate garbage() {
  return candidateOf(Kind::Garbage);
}
// A candidate still arriving; knownId: its CRC will be checkable (a real frame may be coming).
Candidate incomplete(bool knownId) {
  Candidate c = candidateOf(Kind::NeedMore);
  c.plausible = knownId;
  return c;
}
Candidate badCrc() {
  return candidateOf(Kind::BadCrc);
}

bool crcMatches(std::span<const std::uint8_t> frame, std::size_t crcAt, std::uint8_t crcExtra) {
  std::uint16_t crc = crcX25(frame.subspan(1, crcAt - 1));
  crc = crcAccumulate(crcExtra, crc);
  return frame[crcAt] == (crc & 0xFF) && frame[crcAt + 1] == (crc >> 8);
}

// A payload longer than the message allows is as bad as a failed CRC (subset ids only); a
// MAVLink 1 frame has no truncation and no extensions, so its payload is at least the base fields.
bool lengthFits(std::uint32_t msgid, std::size_t length, bool mavlink1) {
  const MessageInfo* info = findMessageInfo(msgid);
  return info == nullptr || (length <= info->maxLength && (!mavlink1 || length >= info->minLength));
}

}  // namespace

FrameDecoder::FrameDecoder()
    : FrameDecoder([](std::uint32_t id) -> std::optional<std::uint8_t> {
        const MessageInfo* info = findMessageInfo(id);
        return info ? std::optional(info->crcExtra) : std::nullopt;
      }) {}

FrameDecoder::FrameDecoder(CrcExtraLookup lookup) : m_lookup(std::move(lookup)) {}

const DecoderStats& FrameDecoder::stats() const {
  return m_stats;
}

void FrameDecoder::reset() {
  m_buffer.clear();
  m_start = 0;
  m_stats = {};
  m_lastSeq.clear();
}

void FrameDecoder::setVerification(std::optional<SigningKey> key, SigningClock* clock) {
  if (key && clock == nullptr)
    throw std::invalid_argument("FrameDecoder::setVerification: a key needs a signing clock");
  m_key = std::move(key);
  m_clock = clock;
  m_replay.clear();
}

std::vector<Frame> FrameDecoder::push(std::span<const std::uint8_t> bytes) {
  m_buffer.insert(m_buffer.end(), bytes.begin(), bytes.end());
  std::vector<Frame> out;
  while (true) {
    const auto begin = m_buffer.begin() + static_cast<std::ptrdiff_t>(m_start);
    const auto magic = std::find_if(begin, m_buffer.end(),
                                    [](std::uint8_t b) { return b == kMagicV2 || b == kMagicV1; });
    discard(static_cast<std::size_t>(magic - begin));
    if (m_start == m_buffer.size())
      break;
    Candidate candidate = parseAt(m_start);
    if (candidate.kind == Kind::NeedMore)
      break;
    if (candidate.kind == Kind::Garbage || candidate.kind == Kind::BadCrc) {
      m_stats.badCrc += candidate.kind == Kind::BadCrc ? 1 : 0;
      discard(1);  // only the magic byte: a real frame may start right after it
      continue;
    }
    accept(candidate, out);
  }
  if (m_start > kCompactThreshold || m_start == m_buffer.size()) {
    m_buffer.erase(m_buffer.begin(), m_buffer.begin() + static_cast<std::ptrdiff_t>(m_start));
    m_start = 0;
  }
  return out;
}

void FrameDecoder::discard(std::size_t count) {
  m_stats.bytesDiscarded += count;
  m_start += count;
}

FrameDecoder::Candidate FrameDecoder::parseAt(std::size_t pos) const {
  const auto bytes = std::span(m_buffer).subspan(pos);
  Candidate candidate = bytes[0] == kMagicV2 ? parseV2(bytes) : parseV1(bytes);
  return checkUnverified(std::move(candidate), pos);
}

// A candidate whose CRC could not be checked (unknown id) or whose bytes have not all arrived
// yields to a verified frame that starts inside it: garbage must not swallow good frames.
FrameDecoder::Candidate FrameDecoder::checkUnverified(Candidate candidate, std::size_t pos) const {
  const bool complete = candidate.kind == Kind::V2 || candidate.kind == Kind::V1;
  if (!(candidate.kind == Kind::NeedMore || (complete && !candidate.verified)))
    return candidate;
  const std::size_t claimed =
      candidate.kind == Kind::NeedMore ? m_buffer.size() - pos : candidate.size;
  switch (frameInside(pos, claimed)) {
    case Inside::GoodFrame:
      return garbage();
    case Inside::Unsure:  // a verified frame right behind it says the length was right
      return complete && verifiedAt(pos + candidate.size) ? candidate : needMore();
    case Inside::None:
      return candidate;
  }
  return candidate;
}

bool FrameDecoder::verifiedAt(std::size_t pos) const {
  if (pos >= m_buffer.size() || (m_buffer[pos] != kMagicV2 && m_buffer[pos] != kMagicV1))
    return false;
  const auto bytes = std::span(m_buffer).subspan(pos);
  return (bytes[0] == kMagicV2 ? parseV2(bytes) : parseV1(bytes)).verified;
}

FrameDecoder::Inside FrameDecoder::frameInside(std::size_t pos, std::size_t size) const {
  Inside result = Inside::None;
  for (std::size_t q = pos + 1; q < pos + size && q < m_buffer.size(); ++q) {
    if (m_buffer[q] != kMagicV2 && m_buffer[q] != kMagicV1)
      continue;
    const auto bytes = std::span(m_buffer).subspan(q);
    const Candidate inner = bytes[0] == kMagicV2 ? parseV2(bytes) : parseV1(bytes);
    if (inner.verified)
      return Inside::GoodFrame;
    if (inner.kind == Kind::NeedMore && inner.plausible)
      result = Inside::Unsure;  // a frame of a known id may be arriving: wait for it
  }
  return result;
}

FrameDecoder::Candidate FrameDecoder::parseV2(std::span<const std::uint8_t> bytes) const {
  if (bytes.size() < kHeaderLengthV2)
    return needMore();
  const std::uint8_t incompat = bytes[2];
  if ((incompat & ~kIncompatSigned) != 0)
    return garbage();  // a flag this implementation does not understand: cannot parse the frame
  const std::size_t length = bytes[1];
  const std::size_t crcAt = kHeaderLengthV2 + length;
  const std::size_t size =
      crcAt + kChecksumLength + (incompat & kIncompatSigned ? kSignatureLength : 0);
  const std::uint32_t msgid =
      bytes[7] | (bytes[8] << 8) | (static_cast<std::uint32_t>(bytes[9]) << 16);
  const std::optional<std::uint8_t> crcExtra = m_lookup(msgid);
  if (bytes.size() < size)
    return incomplete(crcExtra.has_value() && lengthFits(msgid, length, false));
  Candidate c = candidateOf(Kind::V2, size);
  c.frame.incompatFlags = incompat;
  c.frame.compatFlags = bytes[3];
  c.frame.seq = bytes[4];
  c.frame.sysid = bytes[5];
  c.frame.compid = bytes[6];
  c.frame.msgid = msgid;
  if (crcExtra) {
    if (!crcMatches(bytes, crcAt, *crcExtra) || !lengthFits(msgid, length, false))
      return badCrc();
    c.verified = c.frame.crcChecked = true;
  }
  c.frame.payload.assign(bytes.begin() + kHeaderLengthV2, bytes.begin() + crcAt);
  return c;
}

FrameDecoder::Candidate FrameDecoder::parseV1(std::span<const std::uint8_t> bytes) const {
  if (bytes.size() < kHeaderLengthV1)
    return needMore();
  const std::size_t crcAt = kHeaderLengthV1 + bytes[1];
  const std::size_t size = crcAt + kChecksumLength;
  const std::optional<std::uint8_t> crcExtra = m_lookup(bytes[5]);
  if (bytes.size() < size)
    return incomplete(crcExtra.has_value() && lengthFits(bytes[5], bytes[1], true));
  Candidate c = candidateOf(Kind::V1, size);
  if (crcExtra) {
    if (!crcMatches(bytes, crcAt, *crcExtra) || !lengthFits(bytes[5], bytes[1], true))
      return badCrc();
    c.verified = true;
  }
  return c;
}

void FrameDecoder::accept(Candidate& candidate, std::vector<Frame>& out) {
  const auto bytes = std::span(m_buffer).subspan(m_start, candidate.size);
  m_start += candidate.size;
  if (candidate.kind == Kind::V1) {
    ++m_stats.mavlink1Skipped;
    return;
  }
  Frame& frame = candidate.frame;
  if (!passesVerification(frame, bytes))
    return;
  ++m_stats.frames;
  m_stats.unknownMessages += frame.crcChecked ? 0 : 1;
  m_stats.signedFrames += (frame.incompatFlags & kIncompatSigned) ? 1 : 0;
  countSequence(frame);
  out.push_back(std::move(frame));
}

bool FrameDecoder::passesVerification(const Frame& frame, std::span<const std::uint8_t> bytes) {
  const bool isSigned = (frame.incompatFlags & kIncompatSigned) != 0;
  if (!m_key) {
    m_stats.signedDropped += isSigned ? 1 : 0;
    return !isSigned;
  }
  if (!isSigned) {
    const bool allowed = frame.msgid == kRadioStatusId;
    m_stats.unsignedDropped += allowed ? 0 : 1;
    return allowed;
  }
  if (!signatureMatches(*m_key, bytes)) {
    ++m_stats.badSignature;
    return false;
  }
  const SigningTime timestamp = signatureTimestamp(bytes);
  const std::uint8_t linkId = bytes[bytes.size() - kSignatureLength];
  switch (m_replay.accept(linkId, frame.sysid, frame.compid, timestamp, m_clock->now())) {
    case ReplayGuard::Verdict::Replayed:
      ++m_stats.replayed;
      return false;
    case ReplayGuard::Verdict::TooOld:
      ++m_stats.staleTimestamp;
      return false;
    case ReplayGuard::Verdict::Fresh:
      break;
  }
  m_clock->observe(timestamp);
  return true;
}

void FrameDecoder::countSequence(const Frame& frame) {
  const auto key = static_cast<std::uint16_t>(frame.sysid << 8 | frame.compid);
  const auto last = m_lastSeq.find(key);
  // The modular rule alone (the C library's) counts a repeat as 255 lost, a whole lap; a relay
  // that sends a frame twice is far likelier than exactly 255 frames vanishing.
  if (last != m_lastSeq.end()) {
    if (frame.seq == last->second) {
      ++m_stats.duplicates;
      return;
    }
    const auto expected = static_cast<std::uint8_t>(last->second + 1);
    m_stats.framesLost += static_cast<std::uint8_t>(frame.seq - expected);
  }
  m_lastSeq[key] = frame.seq;
}

}  // namespace bd::mav
