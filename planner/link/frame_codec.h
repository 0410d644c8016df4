// SPDX-License-Identifier: MIT
// MAVLink 2 framing: an encoder (trailing-zero truncation, sequence counter, optional signing) and
// a decoder that finds frames in a byte stream, resynchronises after garbage, applies the signing
// policy and counts what it saw.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

#include "planner/link/messages.h"
#include "planner/link/signing.h"

namespace bd::mav {

inline constexpr std::uint8_t kMagicV2 = 0xFD;
inline constexpr std::uint8_t kMagicV1 = 0xFE;
inline constexpr std::uint8_t kIncompatSigned = 0x01;  // MAVLINK_IFLAG_SIGNED
inline constexpr std::size_t kHeaderLengthV2 = 10;     // magic .. msgid
inline constexpr std::size_t kHeaderLengthV1 = 6;
inline constexpr std::size_t kChecksumLength = 2;
inline constexpr std::size_t kSignatureLength = kSignatureBlockLength;  // 13
// RADIO_STATUS (common.xml), which a decoder with a key still accepts unsigned: telemetry radios
// insert it into the stream and cannot sign (the signing guide's "accepting unsigned packets").
inline constexpr std::uint32_t kRadioStatusId = 109;

struct Frame {  // one decoded MAVLink 2 frame
  std::uint8_t incompatFlags = 0, compatFlags = 0, seq = 0, sysid = 0, compid = 0;
  std::uint32_t msgid = 0;
  std::vector<std::uint8_t> payload;  // as received (possibly truncated)
  bool crcChecked = false;            // false: id unknown to the lookup, CRC not checkable
};

class FrameEncoder {  // MAVLink 2, trailing-zero truncation, sequence counter
 public:
  FrameEncoder(std::uint8_t sysid, std::uint8_t compid);
  std::vector<std::uint8_t> encode(const Message& m);             // one whole frame
  void encode(const Message& m, std::vector<std::uint8_t>& out);  // appends

  // From now on every frame is signed (incompat flag 0x01, the 13-byte block) with `key`, this
  // link's id and the next timestamp of `clock`, which must outlive the encoder (share it with
  // the decoder of the same link, whose verified timestamps it then follows).
  void setSigning(const SigningKey& key, std::uint8_t linkId, SigningClock* clock);
  void clearSigning();  // unsigned frames again

 private:
  std::uint8_t m_sysid;
  std::uint8_t m_compid;
  std::uint8_t m_seq = 0;
  std::optional<SigningKey> m_key;
  std::uint8_t m_linkId = 0;
  SigningClock* m_clock = nullptr;
};

struct DecoderStats {
  std::uint64_t frames = 0;           // MAVLink 2 frames returned (incl. unknown ids)
  std::uint64_t badCrc = 0;           // known id, but the CRC failed or the payload is too long
  std::uint64_t mavlink1Skipped = 0;  // whole MAVLink 1 frames recognised and dropped
  std::uint64_t unknownMessages = 0;  // frames returned with crcChecked = false
  std::uint64_t bytesDiscarded = 0;   // bytes that belonged to no frame
  std::uint64_t framesLost = 0;       // sequence gaps per (sysid, compid), mod 256
  std::uint64_t duplicates = 0;       // frames repeating their sender's last sequence number
  std::uint64_t signedFrames = 0;     // returned frames that carried a signature (verified)
  // Frames the verification policy dropped (whole: the framing is the same with or without it;
  // they count in none of the counters above, the sequence counters included):
  std::uint64_t signedDropped = 0;    // no key: signed frames (not verifiable, so not accepted)
  std::uint64_t unsignedDropped = 0;  // a key: unsigned frames other than RADIO_STATUS
  std::uint64_t badSignature = 0;     // a key: signed frames whose signature is not the key's
  std::uint64_t replayed = 0;         // a key: timestamp not newer than its stream's last
  std::uint64_t staleTimestamp = 0;   // a key: a new stream more than a minute behind our clock
};

class FrameDecoder {
 public:
  using CrcExtraLookup = std::function<std::optional<std::uint8_t>(std::uint32_t msgid)>;
  FrameDecoder();                                                // the subset's CRC_EXTRA table
  explicit FrameDecoder(CrcExtraLookup);                         // e.g. a larger table in tests
  std::vector<Frame> push(std::span<const std::uint8_t> bytes);  // complete frames found
  const DecoderStats& stats() const;
  void reset();  // the buffer, the stats and the sequence counters; not the verification

  // The signing policy (the signing guide's rules). With a key: a signed frame is returned only if
  // its signature is the key's and it is no replay (ReplayGuard, against `clock`, which then
  // follows its timestamp); unsigned frames are dropped except RADIO_STATUS. Without one (the
  // default): signed frames are dropped, as an implementation that does not verify must. `clock`
  // must be set with a key and outlive the decoder. Setting it starts a new replay table.
  void setVerification(std::optional<SigningKey> key, SigningClock* clock);

  struct Candidate;  // what the bytes at one magic byte turned out to be (frame_decoder.cpp)

 private:
  enum class Inside { None, GoodFrame, Unsure };
  Candidate parseAt(std::size_t pos) const;
  Candidate parseV2(std::span<const std::uint8_t> bytes) const;
  Candidate parseV1(std::span<const std::uint8_t> bytes) const;
  Candidate checkUnverified(Candidate candidate, std::size_t pos) const;
  Inside frameInside(std::size_t pos, std::size_t size) const;
  bool verifiedAt(std::size_t pos) const;
  void accept(Candidate& candidate, std::vector<Frame>& out);
  bool passesVerification(const Frame& frame, std::span<const std::uint8_t> bytes);
  void countSequence(const Frame& frame);
  void discard(std::size_t count);

  CrcExtraLookup m_lookup;
  std::vector<std::uint8_t> m_buffer;
  std::size_t m_start = 0;  // first unread byte of m_buffer
  DecoderStats m_stats;
  std::unordered_map<std::uint16_t, std::uint8_t> m_lastSeq;  // key: sysid << 8 | compid
  std::optional<SigningKey> m_key;
  SigningClock* m_clock = nullptr;
  ReplayGuard m_replay;
};

// Convenience: the message a frame holds (nullopt: unknown id, CRC not checked or bad length).
std::optional<Message> decodeMessage(const Frame& f);

}  // namespace bd::mav
