// SPDX-License-Identifier: MIT
#include "planner/link/frame_codec.h"

#include <gtest/gtest.h>

#include "planner/link/crc.h"
#include "planner/optimizers/random.h"
#include "tests/planner/link/link_test_samples.h"

namespace bd::mav {
namespace {

using Bytes = std::vector<std::uint8_t>;

void append(Bytes& out, const Bytes& more) {
  out.insert(out.end(), more.begin(), more.end());
}

// Recomputes the CRC of a hand-made MAVLink 2 (or 1) frame after its header or payload was edited.
void fixCrc(Bytes& frame, std::size_t crcAt, std::uint8_t crcExtra) {
  std::uint16_t crc = crcX25(std::span(frame).subspan(1, crcAt - 1));
  crc = crcAccumulate(crcExtra, crc);
  frame[crcAt] = crc & 0xFF;
  frame[crcAt + 1] = crc >> 8;
}

std::vector<Message> decodeAll(const std::vector<Frame>& frames) {
  std::vector<Message> out;
  for (const Frame& f : frames) {
    std::optional<Message> m = decodeMessage(f);
    EXPECT_TRUE(m.has_value()) << "msgid " << f.msgid;
    if (m)
      out.push_back(*m);
  }
  return out;
}

Bytes encodeAll(FrameEncoder& encoder, const std::vector<Message>& messages) {
  Bytes out;
  for (const Message& m : messages)
    encoder.encode(m, out);
  return out;
}

TEST(MavFrameEncoder, WritesTheMavlink2Header) {
  FrameEncoder encoder(255, 190);
  encoder.encode(MissionItemReached{7});
  const Bytes frame = encoder.encode(Odometry{});
  ASSERT_GE(frame.size(), 12u);
  EXPECT_EQ(frame[0], 0xFD);
  EXPECT_EQ(frame[1], frame.size() - 12);
  EXPECT_EQ(frame[2], 0);  // incompat flags
  EXPECT_EQ(frame[3], 0);  // compat flags
  EXPECT_EQ(frame[4], 1);  // second frame of this encoder
  EXPECT_EQ(frame[5], 255);
  EXPECT_EQ(frame[6], 190);
  EXPECT_EQ(frame[7], 331 & 0xFF);  // 24-bit id, little endian
  EXPECT_EQ(frame[8], 331 >> 8);
  EXPECT_EQ(frame[9], 0);
  std::uint16_t crc = crcX25(std::span(frame).subspan(1, frame.size() - 3));
  crc = crcAccumulate(91, crc);  // ODOMETRY's CRC_EXTRA
  EXPECT_EQ(frame[frame.size() - 2], crc & 0xFF);
  EXPECT_EQ(frame[frame.size() - 1], crc >> 8);
}

TEST(MavFrameEncoder, TruncatesTrailingZerosButKeepsOneByte) {
  FrameEncoder encoder(1, 1);
  EXPECT_EQ(encoder.encode(MissionItemReached{0})[1], 1);  // all-zero payload: one byte left
  EXPECT_EQ(encoder.encode(MissionItemReached{0x0100})[1], 2);
  EXPECT_EQ(encoder.encode(MissionCount{1, 1, 5, 0, 0})[1], 4);  // extensions zero: cut
  EXPECT_EQ(encoder.encode(MissionCount{1, 1, 5, 0, 1})[1], 6);  // opaque_id 1: 01 00 00 00
  EXPECT_EQ(encoder.encode(MissionCount{1, 1, 5, 0, 0x01000000})[1], 9);
  const Bytes odometry = encoder.encode(Odometry{});  // q = (1,0,0,0), frame_id 1 at byte 228
  EXPECT_EQ(odometry[1], 229);
}

TEST(MavFrameDecoder, DecodesEveryMessageOfTheSubsetIncludingTruncatedOnes) {
  FrameEncoder encoder(1, 1);
  std::vector<Message> messages = testing::sampleMessages();
  messages.push_back(MissionCount{1, 1, 3, 0, 0});
  messages.push_back(CommandAck{});
  messages.push_back(Odometry{});
  FrameDecoder decoder;
  const std::vector<Frame> frames = decoder.push(encodeAll(encoder, messages));
  ASSERT_EQ(frames.size(), messages.size());
  EXPECT_TRUE(frames.back().crcChecked);
  EXPECT_EQ(frames.back().sysid, 1);
  EXPECT_TRUE(decodeAll(frames) == messages);
  EXPECT_EQ(decoder.stats().frames, messages.size());
  EXPECT_EQ(decoder.stats().bytesDiscarded, 0u);
  EXPECT_EQ(decoder.stats().framesLost, 0u);
}

TEST(MavFrameDecoder, SplitAcrossPushesOneByteAtATime) {
  FrameEncoder encoder(1, 1);
  const std::vector<Message> messages = testing::sampleMessages();
  const Bytes stream = encodeAll(encoder, messages);
  FrameDecoder decoder;
  std::vector<Frame> frames;
  for (std::uint8_t byte : stream)
    for (Frame& f : decoder.push(std::span(&byte, 1)))
      frames.push_back(std::move(f));
  EXPECT_TRUE(decodeAll(frames) == messages);
  EXPECT_EQ(decoder.stats().bytesDiscarded, 0u);
}

// The samples, each behind up to 40 bytes of garbage, half of them magic bytes.
Bytes samplesInGarbage(std::uint64_t seed) {
  Random random(seed);
  FrameEncoder encoder(1, 1);
  Bytes stream;
  for (const Message& m : testing::sampleMessages()) {
    for (std::uint64_t i = 0, n = random() % 41; i < n; ++i) {
      const std::uint64_t pick = random() % 4;
      stream.push_back(pick == 0   ? kMagicV2
                       : pick == 1 ? kMagicV1
                                   : static_cast<std::uint8_t>(random() % 256));
    }
    append(stream, encoder.encode(m));
  }
  return stream;
}

// Garbage may by chance look like a frame of an unknown id; it is never CRC-checked.
std::vector<Message> checkedMessages(std::vector<Frame> frames) {
  std::erase_if(frames, [](const Frame& f) { return !f.crcChecked; });
  return decodeAll(frames);
}

TEST(MavFrameDecoder, ResynchronisesAfterRandomGarbageFullOfMagicBytes) {
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    const Bytes stream = samplesInGarbage(seed);
    FrameDecoder decoder;
    EXPECT_TRUE(checkedMessages(decoder.push(stream)) == testing::sampleMessages()) << seed;
    EXPECT_GT(decoder.stats().bytesDiscarded, 0u);
  }
}

TEST(MavFrameDecoder, ResynchronisesAfterGarbageArrivingOneByteAtATime) {
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    FrameDecoder decoder;
    std::vector<Frame> frames;
    for (std::uint8_t byte : samplesInGarbage(seed))
      for (Frame& f : decoder.push(std::span(&byte, 1)))
        frames.push_back(std::move(f));
    EXPECT_TRUE(checkedMessages(frames) == testing::sampleMessages()) << seed;
  }
}

TEST(MavFrameDecoder, AFakeHeaderDoesNotSwallowTheFrameBehindIt) {
  FrameEncoder encoder(1, 1);
  // A fake MAVLink 2 header claiming 40 payload bytes of an unknown id, and a fake MAVLink 1
  // header, each right before a real frame: neither may take the real frame's bytes.
  Bytes stream{0xFD, 40, 0, 0, 0, 1, 1, 0x56, 0x34, 0x12};
  append(stream, encoder.encode(testing::sampleMissionItem()));
  stream.insert(stream.end(), {0xFE, 30, 0, 1, 1, 200});
  append(stream, encoder.encode(MissionAck{1, 1, MAV_MISSION_ACCEPTED, 0, 0}));
  FrameDecoder decoder;
  const std::vector<Frame> frames = decoder.push(stream);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].msgid, 73u);
  EXPECT_EQ(frames[1].msgid, 47u);
  EXPECT_EQ(decoder.stats().unknownMessages, 0u);
  EXPECT_EQ(decoder.stats().mavlink1Skipped, 0u);
  EXPECT_EQ(decoder.stats().bytesDiscarded, 16u);
}

TEST(MavFrameDecoder, AnIncompleteFakeFrameYieldsToACompleteGoodFrame) {
  FrameEncoder encoder(1, 1);
  Bytes stream{0xFD, 200, 0, 0, 0, 1, 1, 0, 0, 0};  // claims 212 bytes that never come
  append(stream, encoder.encode(MissionItemReached{3}));
  FrameDecoder decoder;
  const std::vector<Frame> frames = decoder.push(stream);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].msgid, 46u);
}

TEST(MavFrameDecoder, BadCrcIsCountedAndTheNextFrameStillDecodes) {
  FrameEncoder encoder(1, 1);
  Bytes first = encoder.encode(MissionItemReached{1});
  Bytes second = encoder.encode(MissionItemReached{2});
  Bytes third = encoder.encode(MissionItemReached{3});
  second[10] ^= 0x40;  // a payload bit flipped on the line
  Bytes stream = first;
  append(stream, second);
  append(stream, third);
  FrameDecoder decoder;
  const std::vector<Message> got = decodeAll(decoder.push(stream));
  EXPECT_TRUE(got == (std::vector<Message>{MissionItemReached{1}, MissionItemReached{3}}));
  EXPECT_EQ(decoder.stats().badCrc, 1u);
  EXPECT_EQ(decoder.stats().bytesDiscarded, second.size());
  EXPECT_EQ(decoder.stats().framesLost, 1u);  // the corrupted frame's sequence number is missing
}

TEST(MavFrameDecoder, PayloadLongerThanTheMessageAllowsIsBad) {
  Bytes frame{0xFD, 3, 0, 0, 0, 1, 1, 46, 0, 0, 1, 2, 3, 0, 0};  // MISSION_ITEM_REACHED holds 2
  fixCrc(frame, 13, 11);
  FrameDecoder decoder;
  EXPECT_TRUE(decoder.push(frame).empty());
  EXPECT_EQ(decoder.stats().badCrc, 1u);
}

// HEARTBEAT as a MAVLink 1 frame: FE len seq sys comp msgid payload crc.
Bytes mavlink1Heartbeat() {
  Bytes frame{0xFE, 9, 0, 1, 1, 0};
  const Bytes payload = packPayload(Heartbeat{5, MAV_TYPE_GROUND_ROVER, 0, 0, MAV_STATE_ACTIVE, 3});
  append(frame, payload);
  frame.resize(frame.size() + 2);
  fixCrc(frame, 15, 50);
  return frame;
}

TEST(MavFrameDecoder, Mavlink1FramesAreSkippedWhole) {
  FrameEncoder encoder(1, 1);
  Bytes stream = mavlink1Heartbeat();
  append(stream, encoder.encode(MissionItemReached{9}));
  append(stream, mavlink1Heartbeat());
  FrameDecoder decoder;
  const std::vector<Message> got = decodeAll(decoder.push(stream));
  EXPECT_TRUE(got == (std::vector<Message>{MissionItemReached{9}}));
  EXPECT_EQ(decoder.stats().mavlink1Skipped, 2u);
  EXPECT_EQ(decoder.stats().bytesDiscarded, 0u);
  EXPECT_EQ(decoder.stats().badCrc, 0u);
}

TEST(MavFrameDecoder, ACorruptMavlink1FrameDoesNotSwallowData) {
  FrameEncoder encoder(1, 1);
  Bytes v1 = mavlink1Heartbeat();
  v1[8] ^= 1;
  Bytes stream = v1;
  stream.resize(8);  // cut short: the real frame follows inside its claimed length
  append(stream, encoder.encode(MissionItemReached{4}));
  FrameDecoder decoder;
  const std::vector<Message> got = decodeAll(decoder.push(stream));
  EXPECT_TRUE(got == (std::vector<Message>{MissionItemReached{4}}));
  EXPECT_EQ(decoder.stats().mavlink1Skipped, 0u);
  EXPECT_EQ(decoder.stats().badCrc, 1u);
}

TEST(MavFrameDecoder, SequenceGapsAreCountedPerSenderWithWrapAround) {
  FrameEncoder vehicle(1, 1);
  FrameEncoder camera(1, 100);
  Bytes stream;
  for (int i = 0; i < 300; ++i) {
    const Bytes frame = vehicle.encode(MissionItemReached{static_cast<std::uint16_t>(i)});
    const bool dropped = i == 10 || i == 11 || i == 255 || i == 256;  // seq 10, 11, 255, 0
    if (!dropped)
      append(stream, frame);
    if (i % 7 == 0)
      append(stream, camera.encode(Heartbeat{}));  // its own, unbroken sequence
  }
  FrameDecoder decoder;
  decoder.push(stream);
  EXPECT_EQ(decoder.stats().framesLost, 4u);
  EXPECT_EQ(decoder.stats().duplicates, 0u);
  EXPECT_EQ(decoder.stats().frames, 296u + 43u);
}

// The C library's rule, seq - (last + 1) mod 256, counts a repeated frame as 255 lost; the Robot
// panel's "frames lost" jumped by 255 on a line that duplicates.
TEST(MavFrameDecoder, ARepeatOfTheLastSequenceNumberIsADuplicateNotAWholeLapLost) {
  FrameEncoder vehicle(1, 1);
  FrameEncoder camera(1, 100);
  Bytes stream;
  std::uint64_t expectedFrames = 0;
  const auto send = [&](const Bytes& frame, int times) {
    for (int k = 0; k < times; ++k)
      append(stream, frame);
    expectedFrames += static_cast<std::uint64_t>(times);
  };
  for (int i = 0; i < 260; ++i) {
    const Bytes frame = vehicle.encode(MissionItemReached{static_cast<std::uint16_t>(i)});
    if (i == 20 || i == 21)  // seq 20, 21 lost
      continue;
    const int times = i == 3 ? 2 : i == 22 ? 3 : i == 255 ? 2 : 1;  // seq 3 twice, 22 three times
    send(frame, times);
    if (i == 100)
      send(camera.encode(Heartbeat{}), 2);  // the other sender's duplicate counts too, once
  }
  FrameDecoder decoder;
  const std::vector<Frame> frames = decoder.push(stream);
  EXPECT_EQ(frames.size(), expectedFrames);  // duplicates are still returned
  EXPECT_EQ(decoder.stats().frames, expectedFrames);
  EXPECT_EQ(decoder.stats().duplicates, 1u + 2u + 1u + 1u);
  EXPECT_EQ(decoder.stats().framesLost, 2u);  // the gap after a duplicate is still a gap
}

// Was SignedFramesAreReturnedWithTheSignatureSkipped: signed frames were returned unverified.
// Now a decoder without a key drops them (the signing guide: an implementation that does not
// verify must not accept signed packets), still whole, signature included (signing_test.cpp
// covers verification with a key).
TEST(MavFrameDecoder, WithoutAKeySignedFramesAreDroppedWholeSignatureIncluded) {
  FrameEncoder encoder(1, 1);
  Bytes frame = encoder.encode(MissionItemReached{77});
  frame[2] = kIncompatSigned;
  fixCrc(frame, frame.size() - 2, 11);                // the flags are under the CRC
  frame.insert(frame.end(), kSignatureLength, 0xFD);  // link id, timestamp, signature
  append(frame, encoder.encode(MissionItemReached{78}));
  FrameDecoder decoder;
  const std::vector<Frame> frames = decoder.push(frame);
  EXPECT_TRUE(decodeAll(frames) == (std::vector<Message>{MissionItemReached{78}}));
  EXPECT_EQ(decoder.stats().signedDropped, 1u);
  EXPECT_EQ(decoder.stats().signedFrames, 0u);
  EXPECT_EQ(decoder.stats().frames, 1u);
  EXPECT_EQ(decoder.stats().bytesDiscarded, 0u);
}

TEST(MavFrameDecoder, UnknownIncompatibilityFlagsAreDiscarded) {
  FrameEncoder encoder(1, 1);
  Bytes frame = encoder.encode(MissionItemReached{5});
  frame[2] = 0x02;
  fixCrc(frame, frame.size() - 2, 11);
  const std::size_t bad = frame.size();
  append(frame, encoder.encode(MissionItemReached{6}));
  FrameDecoder decoder;
  const std::vector<Message> got = decodeAll(decoder.push(frame));
  EXPECT_TRUE(got == (std::vector<Message>{MissionItemReached{6}}));
  EXPECT_EQ(decoder.stats().bytesDiscarded, bad);
}

Bytes unknownFrame() {
  Bytes frame{0xFD, 4, 0, 0, 0, 1, 1, 0x56, 0x34, 0x12, 10, 20, 30, 40, 0x11, 0x22};
  return frame;
}

TEST(MavFrameDecoder, UnknownIdIsReturnedUncheckedAndCounted) {
  FrameEncoder encoder(1, 1);
  Bytes stream = unknownFrame();
  append(stream, encoder.encode(MissionItemReached{1}));
  FrameDecoder decoder;
  const std::vector<Frame> frames = decoder.push(stream);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].msgid, 0x123456u);
  EXPECT_FALSE(frames[0].crcChecked);
  EXPECT_EQ(frames[0].payload, (Bytes{10, 20, 30, 40}));
  EXPECT_FALSE(decodeMessage(frames[0]).has_value());
  EXPECT_EQ(decoder.stats().unknownMessages, 1u);
}

TEST(MavFrameDecoder, AnUnknownFrameWaitsOnlyWhileAKnownFrameMayStartInsideIt) {
  // Its payload holds what could be the start of a MAVLink 1 HEARTBEAT (9 payload bytes).
  const Bytes unknown{0xFD, 6, 0, 0, 0, 1, 1, 0x56, 0x34, 0x12, 0xFE, 9, 1, 1, 1, 0, 0x11, 0x22};
  FrameDecoder alone;
  EXPECT_TRUE(alone.push(unknown).empty());  // it might be garbage hiding a frame: wait
  FrameEncoder encoder(1, 1);
  EXPECT_EQ(alone.push(encoder.encode(MissionItemReached{8})).size(), 2u);  // the next frame says
  FrameDecoder decoder;                                                     // the same in one push
  Bytes stream = unknown;
  append(stream, encoder.encode(MissionItemReached{9}));
  const std::vector<Frame> frames = decoder.push(stream);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_FALSE(frames[0].crcChecked);
  EXPECT_EQ(frames[1].msgid, 46u);
}

TEST(MavFrameDecoder, ALargerLookupChecksMoreIds) {
  Bytes frame = unknownFrame();
  FrameDecoder decoder([](std::uint32_t id) -> std::optional<std::uint8_t> {
    return id == 0x123456 ? std::optional<std::uint8_t>(7) : std::nullopt;
  });
  EXPECT_TRUE(decoder.push(frame).empty());  // its CRC was never computed with 7
  EXPECT_EQ(decoder.stats().badCrc, 1u);
  fixCrc(frame, 14, 7);
  const std::vector<Frame> frames = decoder.push(frame);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_TRUE(frames[0].crcChecked);
  decoder.reset();
  EXPECT_EQ(decoder.stats().badCrc, 0u);
}

}  // namespace
}  // namespace bd::mav
