// SPDX-License-Identifier: MIT
#include "tests/support/fault_injector.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>

namespace bd {
namespace {

// A MAVLink 2 frame of `payload` bytes (header and CRC bytes made up: the injector only looks at
// magic and length), its bytes avoiding the magic values so that they cannot start a frame.
std::vector<std::uint8_t> fakeFrameV2(std::uint8_t payload, std::uint8_t tag,
                                      bool isSigned = false) {
  std::vector<std::uint8_t> f = {0xFD, payload, std::uint8_t(isSigned ? 1 : 0), 0, tag, 1, 1, 73,
                                 0,    0};
  for (int i = 0; i < payload + 2 + (isSigned ? 13 : 0); ++i)
    f.push_back(std::uint8_t(i % 200));
  return f;
}
std::vector<std::uint8_t> fakeFrameV1(std::uint8_t payload, std::uint8_t tag) {
  std::vector<std::uint8_t> f = {0xFE, payload, tag, 1, 1, 0};
  for (int i = 0; i < payload + 2; ++i)
    f.push_back(std::uint8_t(i % 200));
  return f;
}

struct Stream {
  std::vector<std::uint8_t> bytes;
  int frames = 0;
  std::size_t garbage = 0;
};

// n frames of assorted kinds and lengths, with loose garbage bytes between some of them.
Stream mixedStream(int n) {
  Stream s;
  for (int i = 0; i < n; ++i) {
    std::vector<std::uint8_t> f = i % 7 == 3 ? fakeFrameV1(std::uint8_t(i % 40), std::uint8_t(i))
                                  : i % 11 == 5
                                      ? fakeFrameV2(9, std::uint8_t(i), true)
                                      : fakeFrameV2(std::uint8_t(i % 60), std::uint8_t(i));
    s.bytes.insert(s.bytes.end(), f.begin(), f.end());
    ++s.frames;
    if (i % 5 == 0) {
      for (std::uint8_t g : {0x00, 0x55, 0xAA})
        s.bytes.push_back(g);
      s.garbage += 3;
    }
  }
  return s;
}

TEST(FaultInjector, NoFaultsPassesEverythingThroughEvenInPieces) {
  const Stream s = mixedStream(200);
  FaultInjector injector({}, 1);
  std::vector<std::uint8_t> out;
  for (std::size_t i = 0; i < s.bytes.size(); i += 17) {  // chunks that split frames
    const auto piece = std::span(s.bytes).subspan(i, std::min<std::size_t>(17, s.bytes.size() - i));
    const auto got = injector.process(piece, 0);
    out.insert(out.end(), got.begin(), got.end());
  }
  EXPECT_EQ(out, s.bytes);
  EXPECT_EQ(injector.counts().framesSeen, static_cast<std::uint64_t>(s.frames));
}

TEST(FaultInjector, DroppingEveryFrameLeavesOnlyTheGarbage) {
  const Stream s = mixedStream(100);
  FaultInjector injector({.dropFrame = 1.0}, 1);
  const auto out = injector.process(s.bytes, 0);
  EXPECT_EQ(out.size(), s.garbage);
  EXPECT_EQ(injector.counts().framesDropped, static_cast<std::uint64_t>(s.frames));
}

TEST(FaultInjector, DroppedAndDuplicatedFramesAreCountedAndWhole) {
  const Stream s = mixedStream(3000);
  FaultInjector injector({.dropFrame = 0.05, .duplicateFrame = 0.02}, 99);
  const auto out = injector.process(s.bytes, 0);
  const auto& c = injector.counts();
  EXPECT_EQ(c.framesSeen, 3000u);
  // Binomial counts within 5 standard deviations.
  EXPECT_NEAR(double(c.framesDropped), 150.0, 5 * std::sqrt(3000 * 0.05 * 0.95));
  EXPECT_NEAR(double(c.framesDuplicated), 0.95 * 60.0, 5 * std::sqrt(2850 * 0.02 * 0.98));
  // The output is whole frames and the garbage: pass it through a clean injector to count them.
  FaultInjector counter({}, 1);
  EXPECT_EQ(counter.process(out, 0).size(), out.size());
  EXPECT_EQ(counter.counts().framesSeen, 3000 - c.framesDropped + c.framesDuplicated);
}

TEST(FaultInjector, CorruptionFlipsExactlyOneBitPerCountedByte) {
  std::vector<std::uint8_t> in(100000);
  for (std::size_t i = 0; i < in.size(); ++i)
    in[i] = std::uint8_t((i * 7) % 250);  // no 0xFD/0xFE
  FaultInjector injector({.corruptByte = 0.01}, 5);
  const auto out = injector.process(in, 0);
  ASSERT_EQ(out.size(), in.size());
  std::uint64_t differing = 0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (in[i] == out[i])
      continue;
    ++differing;
    EXPECT_EQ(std::popcount(unsigned(in[i] ^ out[i])), 1) << i;
  }
  EXPECT_EQ(differing, injector.counts().bytesCorrupted);
  EXPECT_NEAR(double(differing), 1000.0, 5 * std::sqrt(100000 * 0.01 * 0.99));
}

TEST(FaultInjector, ByteDropsAndDuplicatesChangeTheLengthByTheirCounts) {
  const Stream s = mixedStream(500);
  FaultInjector injector({.dropByte = 0.01, .duplicateByte = 0.02}, 11);
  const auto out = injector.process(s.bytes, 0);
  const auto& c = injector.counts();
  EXPECT_GT(c.bytesDropped, 0u);
  EXPECT_GT(c.bytesDuplicated, 0u);
  EXPECT_EQ(out.size(), s.bytes.size() - c.bytesDropped + c.bytesDuplicated);
}

TEST(FaultInjector, DelayedFramesComeOutWhenDue) {
  const auto a = fakeFrameV2(5, 1), b = fakeFrameV2(6, 2);
  FaultInjector injector({.delayFrame = 1.0, .delay = 300}, 1);
  EXPECT_TRUE(injector.process(a, 100).empty());
  EXPECT_TRUE(injector.process(b, 200).empty());
  EXPECT_TRUE(injector.release(399).empty());
  EXPECT_EQ(injector.release(400), a);
  EXPECT_EQ(injector.release(1000), b);
  EXPECT_EQ(injector.counts().framesDelayed, 2u);
}

TEST(FaultInjector, AnIncompleteFrameWaitsAndFlushGivesItBack) {
  const auto frame = fakeFrameV2(20, 1);
  FaultInjector injector({}, 1);
  EXPECT_TRUE(injector.process(std::span(frame).first(10), 0).empty());
  EXPECT_EQ(injector.flush(), std::vector<std::uint8_t>(frame.begin(), frame.begin() + 10));
}

TEST(FaultInjector, SameSeedSameOutputOtherSeedOtherOutput) {
  const Stream s = mixedStream(1000);
  const FaultRates rates{.corruptByte = 0.01,
                         .dropByte = 0.001,
                         .duplicateByte = 0.001,
                         .dropFrame = 0.05,
                         .duplicateFrame = 0.01};
  FaultInjector first(rates, 42), second(rates, 42), other(rates, 43);
  const auto out1 = first.process(s.bytes, 0);
  EXPECT_EQ(second.process(s.bytes, 0), out1);
  EXPECT_EQ(second.counts().bytesCorrupted, first.counts().bytesCorrupted);
  EXPECT_EQ(second.counts().framesDropped, first.counts().framesDropped);
  EXPECT_NE(other.process(s.bytes, 0), out1);
}

}  // namespace
}  // namespace bd
