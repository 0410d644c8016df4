// SPDX-License-Identifier: MIT
// MAVLink 2 signing: OpenSSL's SHA-256, the passphrase key, key files, the signing clock and its
// state file, the replay rule, and the encoder and decoder with a key (node_interop_test.cpp
// checks the signatures against node-mavlink's).
#include "planner/link/signing.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "planner/core/input_error.h"
#include "planner/link/frame_codec.h"
#include "planner/optimizers/random.h"
#include "tests/planner/link/link_test_samples.h"
#include "tests/planner/link/signing_test_support.h"

namespace bd::mav {
namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<std::uint8_t>;
using testing::testKey;

std::string hexOf(const Sha256Digest& d) {
  return SigningKey(d).hex();
}

Sha256Digest sha256Of(std::string_view text) {
  return sha256(std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

// A fresh, empty directory of this test (two checkouts may run the tests at once).
fs::path scratchDir() {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(::testing::TempDir()) /
                       ("bd_signing_" + std::to_string(::getpid()) + "_" + test->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void writeText(const fs::path& path, const std::string& text, fs::perms mode) {
  std::ofstream(path, std::ios::binary) << text;
  fs::permissions(path, mode);
}

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

// 2025-01-01 00:00:00 UTC in signing time: (1735689600 - 1420070400) s x 100000.
constexpr SigningTime k2025 = 31'561'920'000'000;
constexpr SigningTime kSecond = kSigningTicksPerSecond;

// --- SHA-256 and keys ---------------------------------------------------------------------------

TEST(MavSigningSha256, OpenSslGivesTheFipsVectors) {  // FIPS 180-2, appendix B
  EXPECT_EQ(hexOf(sha256Of("abc")),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(hexOf(sha256Of("")),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(hexOf(sha256Of("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq")),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(MavSigningKey, APassphraseKeyIsTheSha256OfItsUtf8Bytes) {
  // The FIPS vector again, reached through keyFromPassphrase (node_interop_test.cpp compares
  // other passphrases, non-ASCII ones included, with node-mavlink's MavLinkPacketSignature.key).
  EXPECT_EQ(keyFromPassphrase("abc").hex(),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_NE(keyFromPassphrase("abc").hex(), keyFromPassphrase("abd").hex());
  EXPECT_EQ(errorOf([] { keyFromPassphrase(""); }), "an empty passphrase gives no signing key");
}

TEST(MavSigningKeyFile, ANewKeyFileIsOwnerOnlyAndReadsBack) {
  const fs::path dir = scratchDir();
  const std::string path = (dir / "robot.key").string();
  const SigningKey key = writeNewKeyFile(path);
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0600u);
  EXPECT_EQ(readText(path), key.hex() + "\n");
  EXPECT_EQ(readKeyFile(path).hex(), key.hex());
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1)
      << "a temporary file was left";
  const std::string other = (dir / "other.key").string();
  EXPECT_NE(writeNewKeyFile(other).hex(), key.hex());  // random
}

TEST(MavSigningKeyFile, ANewKeyNeverReplacesAnExistingFile) {
  const fs::path dir = scratchDir();
  const std::string path = (dir / "robot.key").string();
  const SigningKey key = writeNewKeyFile(path);
  EXPECT_EQ(errorOf([&] { writeNewKeyFile(path); }),
            path +
                ": a file is already there: the key in use is kept (move it away to make a new "
                "one)");
  EXPECT_EQ(readKeyFile(path).hex(), key.hex());
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  EXPECT_NE(errorOf([&] {
              writeNewKeyFile((dir / "missing" / "k").string());
            }).find("cannot write the signing key (No such file or directory)"),
            std::string::npos);
}

TEST(MavSigningKeyFile, AFileOthersMayReadIsRefused) {
  const std::string path = (scratchDir() / "robot.key").string();
  const std::string hex = testKey(1).hex();
  using fs::perms;
  writeText(path, hex + "\n",
            perms::owner_read | perms::owner_write | perms::group_read | perms::others_read);
  EXPECT_EQ(errorOf([&] { readKeyFile(path); }),
            path + ": the signing key is readable by others (mode 0644): chmod 600 " + path);
  fs::permissions(path, perms::owner_read | perms::group_read);
  EXPECT_EQ(errorOf([&] { readKeyFile(path); }),
            path + ": the signing key is readable by others (mode 0440): chmod 600 " + path);
  fs::permissions(path, perms::owner_read | perms::owner_write | perms::others_write);
  EXPECT_NE(errorOf([&] { readKeyFile(path); }).find("(mode 0602)"), std::string::npos);
  fs::permissions(path, perms::owner_read);  // 0400 and 0600 are fine
  EXPECT_EQ(readKeyFile(path).hex(), hex);
  fs::permissions(path, perms::owner_read | perms::owner_write);
  EXPECT_EQ(readKeyFile(path).hex(), hex);
}

TEST(MavSigningKeyFile, OnlySixtyFourHexDigitsAreAKey) {
  const std::string path = (scratchDir() / "robot.key").string();
  const fs::perms owner = fs::perms::owner_read | fs::perms::owner_write;
  const std::string hex = testKey(9).hex();
  std::string upper = hex;
  for (char& c : upper)
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  writeText(path, upper + "\r\n", owner);
  EXPECT_EQ(readKeyFile(path).hex(), hex);  // either case, a final CR LF
  writeText(path, hex, owner);
  EXPECT_EQ(readKeyFile(path).hex(), hex);  // no newline
  const std::string expected = path + ": not a signing key: expected 64 hex digits (32 bytes), ";
  writeText(path, hex.substr(1) + "\n", owner);
  EXPECT_EQ(errorOf([&] { readKeyFile(path); }), expected + "found 63 characters");
  writeText(path, hex + "0\n", owner);
  EXPECT_EQ(errorOf([&] { readKeyFile(path); }), expected + "found 65 characters");
  writeText(path, "g" + hex.substr(1), owner);
  EXPECT_EQ(errorOf([&] { readKeyFile(path); }), expected + "found a non-hex character at 1");
  writeText(path, std::string(32, '\x01'), owner);  // 32 raw bytes are not a key file
  EXPECT_EQ(errorOf([&] { readKeyFile(path); }), expected + "found 32 characters");
  EXPECT_EQ(errorOf([&] { readKeyFile(path + ".missing"); }),
            path + ".missing: cannot read the signing key (No such file or directory)");
}

// --- time -----------------------------------------------------------------------------------

TEST(MavSigningTime, TenMicrosecondUnitsSince2015) {
  const std::int64_t epoch2015 = kSigningEpochUnixSeconds * 1'000'000;
  EXPECT_EQ(signingTimeFromUnixMicros(epoch2015), 0u);
  EXPECT_EQ(signingTimeFromUnixMicros(epoch2015 + 19), 1u);
  EXPECT_EQ(signingTimeFromUnixMicros(epoch2015 - 1), 0u);  // before 2015
  EXPECT_EQ(signingTimeFromUnixMicros(1'735'689'600'000'000), k2025);
  EXPECT_GT(wallSigningTime(), k2025);
  EXPECT_LT(wallSigningTime(), SigningTime{1} << 48);
}

TEST(MavSigningClock, NeverGoesBackwards) {
  SigningTime wall = k2025;
  SigningClock clock([&] { return wall; });
  EXPECT_EQ(clock.next(), k2025);
  EXPECT_EQ(clock.next(), k2025 + 1);  // the same wall time: last + 1
  wall = k2025 - 3600 * kSecond;       // the wall clock set back an hour
  EXPECT_EQ(clock.next(), k2025 + 2);
  EXPECT_EQ(clock.now(), k2025 + 2);
  wall = k2025 + 5 * kSecond;
  EXPECT_EQ(clock.next(), k2025 + 5 * kSecond);
  clock.observe(k2025 + 90 * kSecond);  // a verified incoming timestamp ahead of ours
  EXPECT_EQ(clock.now(), k2025 + 90 * kSecond);
  EXPECT_EQ(clock.next(), k2025 + 90 * kSecond + 1);
  clock.observe(k2025);  // one behind changes nothing
  EXPECT_EQ(clock.next(), k2025 + 90 * kSecond + 2);
}

TEST(MavSigningClock, ARestartWithAnEarlierWallClockDoesNotGoBack) {
  const std::string state = (scratchDir() / "signing.timestamp").string();
  SigningTime wall = k2025;
  SigningTime lastIssued = 0;
  {
    SigningClock clock([&] { return wall; }, state);
    for (int i = 0; i < 100; ++i) {  // 100 frames, 0.3 s apart: several reservations
      lastIssued = clock.next();
      wall += 3 * kSecond / 10;
    }
    clock.observe(lastIssued + 4 * kSecond);  // and a verified frame from ahead of us
    lastIssued = clock.next();
    EXPECT_TRUE(clock.persistError().empty());
  }                                    // no shutdown step: a crash here leaves the same file
  wall = k2025 - 24 * 3600 * kSecond;  // restarted with the wall clock a day behind
  SigningClock restarted([&] { return wall; }, state);
  const SigningTime first = restarted.next();
  EXPECT_GT(first, lastIssued);
  EXPECT_LE(first, lastIssued + SigningClock::kReservation + 1);  // at most one reservation ahead
  EXPECT_GT(restarted.next(), first);
}

TEST(MavSigningClock, StartsAtTheWallClockWhenItIsAheadOfTheStateFile) {
  const std::string state = (scratchDir() / "signing.timestamp").string();
  SigningTime wall = k2025;
  {
    SigningClock([&] { return wall; }, state).next();
  }
  wall = k2025 + 3600 * kSecond;
  SigningClock later([&] { return wall; }, state);
  EXPECT_EQ(later.next(), wall);
  EXPECT_EQ(readText(state), std::to_string(wall + SigningClock::kReservation) + "\n");
}

TEST(MavSigningClock, ACorruptOrUnwritableStateFileIsRefused) {
  const fs::path dir = scratchDir();
  const std::string state = (dir / "signing.timestamp").string();
  writeText(state, "12x\n", fs::perms::owner_read | fs::perms::owner_write);
  const auto wall = [] { return k2025; };
  EXPECT_EQ(errorOf([&] { SigningClock(wall, state); }),
            state +
                ": not a signing timestamp (one decimal number expected); remove the file "
                "only if no frame was signed with this key at a later time");
  writeText(state, "", fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_NE(errorOf([&] { SigningClock(wall, state); }), "(no InputError)");
  const std::string unwritable = (dir / "missing" / "signing.timestamp").string();
  EXPECT_NE(errorOf([&] {
              SigningClock(wall, unwritable);
            }).find(unwritable + ": cannot store the signing timestamp"),
            std::string::npos);
}

// --- the replay rule ------------------------------------------------------------------------

TEST(MavSigningReplay, EachStreamMustMoveForward) {
  using V = ReplayGuard::Verdict;
  ReplayGuard guard;
  const SigningTime now = k2025;
  EXPECT_EQ(guard.accept(1, 1, 1, now, now), V::Fresh);
  EXPECT_EQ(guard.accept(1, 1, 1, now, now), V::Replayed);  // the same timestamp again
  EXPECT_EQ(guard.accept(1, 1, 1, now - 1, now), V::Replayed);
  EXPECT_EQ(guard.accept(1, 1, 1, now + 1, now), V::Fresh);
  // Other streams (link id, sysid, compid) have their own last timestamp.
  EXPECT_EQ(guard.accept(2, 1, 1, now - 10, now), V::Fresh);
  EXPECT_EQ(guard.accept(1, 2, 1, now - 10, now), V::Fresh);
  EXPECT_EQ(guard.accept(1, 1, 2, now - 10, now), V::Fresh);
  EXPECT_EQ(guard.accept(2, 1, 1, now - 10, now), V::Replayed);
  EXPECT_EQ(guard.accept(1, 1, 1, now, now), V::Replayed);  // still its own last: now + 1
  guard.clear();
  EXPECT_EQ(guard.accept(1, 1, 1, now, now), V::Fresh);
}

TEST(MavSigningReplay, ANewStreamMayBeAtMostAMinuteBehind) {
  using V = ReplayGuard::Verdict;
  ReplayGuard guard;
  const SigningTime now = k2025;
  EXPECT_EQ(guard.accept(1, 1, 1, now - 60 * kSecond - 1, now), V::TooOld);
  EXPECT_EQ(guard.accept(1, 1, 1, now - 60 * kSecond, now), V::Fresh);    // the C library's bound
  EXPECT_EQ(guard.accept(1, 2, 1, now + 3600 * kSecond, now), V::Fresh);  // ahead is fine
  // Once known, a stream is judged by its own last timestamp only.
  EXPECT_EQ(guard.accept(1, 1, 1, now - 60 * kSecond + 1, now + 3600 * kSecond), V::Fresh);
}

// --- the encoder and decoder with a key -----------------------------------------------------

struct SignedLink {  // a sender's encoder and a receiver's decoder, each end with its own clock
  SigningTime senderWall = k2025, receiverWall = k2025;
  SigningClock senderClock{[this] { return senderWall; }};
  SigningClock receiverClock{[this] { return receiverWall; }};
  FrameEncoder encoder{1, 1};
  FrameDecoder decoder;

  explicit SignedLink(const SigningKey& key, std::uint8_t linkId = 3) {
    encoder.setSigning(key, linkId, &senderClock);
    decoder.setVerification(key, &receiverClock);
  }
  Bytes encodeAll(const std::vector<Message>& messages) {
    Bytes out;
    for (const Message& m : messages)
      encoder.encode(m, out);
    return out;
  }
};

std::vector<Message> decodeAll(const std::vector<Frame>& frames) {
  std::vector<Message> out;
  for (const Frame& f : frames)
    if (const auto m = decodeMessage(f))
      out.push_back(*m);
  return out;
}

TEST(MavSignedFrames, TheEncoderSignsAndTheDecoderVerifies) {
  SignedLink link(testKey(1));
  const std::vector<Message> messages = testing::sampleMessages();
  const Bytes stream = link.encodeAll(messages);
  const std::vector<Frame> frames = link.decoder.push(stream);
  EXPECT_TRUE(decodeAll(frames) == messages);
  EXPECT_EQ(link.decoder.stats().signedFrames, messages.size());
  EXPECT_EQ(link.decoder.stats().badSignature + link.decoder.stats().replayed, 0u);
  for (std::size_t i = 0; i < messages.size(); ++i) {
    const std::size_t at = testing::frameStart(stream, i);
    EXPECT_EQ(stream[at + 2], kIncompatSigned);
    const std::size_t end = testing::frameStart(stream, i + 1);
    const auto frame = std::span(stream).subspan(at, end - at);
    EXPECT_EQ(frame[frame.size() - kSignatureLength], 3);  // the link id
    EXPECT_EQ(signatureTimestamp(frame), k2025 + i);       // one tick per frame
    EXPECT_TRUE(signatureMatches(testKey(1), frame));
    EXPECT_FALSE(signatureMatches(testKey(2), frame));
  }
}

TEST(MavSignedFrames, TheSignatureIsTheFirstSixBytesOfTheSha256) {
  // Recomputed from the guide's formula: sha256_48(key + header + payload + CRC + link + stamp).
  const SigningKey key = testKey(5);
  SignedLink link(key, 0xA5);
  link.senderWall = 0x0000123456789ABC;
  const Bytes frame = link.encoder.encode(MissionItemReached{0x0102});
  ASSERT_EQ(frame.size(), kHeaderLengthV2 + 2 + kChecksumLength + kSignatureLength);
  const std::size_t block = frame.size() - kSignatureLength;
  EXPECT_EQ(frame[block], 0xA5);
  EXPECT_EQ(Bytes(frame.begin() + block + 1, frame.begin() + block + 7),
            (Bytes{0xBC, 0x9A, 0x78, 0x56, 0x34, 0x12}));  // 48 bits, little endian
  Bytes input(key.bytes().begin(), key.bytes().end());
  input.insert(input.end(), frame.begin(), frame.begin() + block + 7);
  const Sha256Digest digest = sha256(input);
  EXPECT_EQ(Bytes(frame.begin() + block + 7, frame.end()),
            Bytes(digest.begin(), digest.begin() + 6));
}

TEST(MavSignedFrames, AWrongKeyIsABadSignature) {
  SignedLink link(testKey(1));
  link.decoder.setVerification(testKey(2), &link.receiverClock);
  const Bytes stream = link.encodeAll(testing::sampleMessages());
  EXPECT_TRUE(link.decoder.push(stream).empty());
  EXPECT_EQ(link.decoder.stats().badSignature, testing::sampleMessages().size());
  EXPECT_EQ(link.decoder.stats().frames, 0u);
  EXPECT_EQ(link.decoder.stats().bytesDiscarded, 0u);  // dropped whole, as frames
}

TEST(MavSignedFrames, AFlippedBitAnywhereIsRejectedAndTheNextFrameStillDecodes) {
  const std::vector<Message> messages = {MissionItemReached{1}, MissionItemReached{2},
                                         MissionItemReached{3}};
  const auto check = [&](const std::function<void(Bytes&)>& edit, const char* what,
                         std::uint64_t DecoderStats::*counter) {
    SCOPED_TRACE(what);
    SignedLink link(testKey(1));
    Bytes stream = link.encodeAll(messages);
    edit(stream);
    const std::vector<Frame> frames = link.decoder.push(stream);
    EXPECT_TRUE(decodeAll(frames) ==
                (std::vector<Message>{MissionItemReached{1}, MissionItemReached{3}}));
    EXPECT_EQ(link.decoder.stats().*counter, 1u);
  };
  // The payload with the CRC made right again: only the signature tells.
  check([](Bytes& s) { testing::forgePayload(s, 1); }, "payload, CRC resealed",
        &DecoderStats::badSignature);
  // Without resealing, the CRC catches it first (the framing, as without signing).
  check([](Bytes& s) { s[testing::frameStart(s, 1) + kHeaderLengthV2] ^= 1; }, "payload",
        &DecoderStats::badCrc);
  check([](Bytes& s) { testing::flipSignatureBit(s, 1, 0); }, "link id",
        &DecoderStats::badSignature);
  check([](Bytes& s) { testing::flipSignatureBit(s, 1, 3); }, "timestamp",
        &DecoderStats::badSignature);
  check([](Bytes& s) { testing::flipSignatureBit(s, 1, 12); }, "signature",
        &DecoderStats::badSignature);
  check(
      [](Bytes& s) {  // the sequence number, under both the CRC and the signature
        const std::size_t at = testing::frameStart(s, 1);
        s[at + 4] ^= 0x80;
        testing::resealCrc(s, at, findMessageInfo(46)->crcExtra);
      },
      "header, CRC resealed", &DecoderStats::badSignature);
}

TEST(MavSignedFrames, AReplayedFrameIsRejected) {
  SignedLink link(testKey(1));
  const Bytes first = link.encodeAll({MissionItemReached{1}, MissionItemReached{2}});
  EXPECT_EQ(link.decoder.push(first).size(), 2u);
  EXPECT_TRUE(link.decoder.push(first).empty());  // the same bytes again
  EXPECT_EQ(link.decoder.stats().replayed, 2u);
  const Bytes second = link.encodeAll({MissionItemReached{3}});
  Bytes stream = second;
  stream.insert(stream.end(), first.begin(), first.end());  // an old frame behind a new one
  EXPECT_TRUE(decodeAll(link.decoder.push(stream)) ==
              (std::vector<Message>{MissionItemReached{3}}));
  EXPECT_EQ(link.decoder.stats().replayed, 4u);
  // reset() drops the buffer and the counters, not the replay table.
  link.decoder.reset();
  EXPECT_TRUE(link.decoder.push(first).empty());
  EXPECT_EQ(link.decoder.stats().replayed, 2u);
}

TEST(MavSignedFrames, AReplayOnAnotherLinkIdIsAnotherStream) {
  SignedLink link(testKey(1));
  FrameEncoder otherLink(1, 1);
  SigningTime otherWall = k2025 - 30 * kSecond;  // its clock half a minute behind
  SigningClock otherClock([&] { return otherWall; });
  otherLink.setSigning(testKey(1), 4, &otherClock);
  EXPECT_EQ(link.decoder.push(link.encoder.encode(MissionItemReached{1})).size(), 1u);
  EXPECT_EQ(link.decoder.push(otherLink.encode(MissionItemReached{2})).size(), 1u);
  EXPECT_EQ(link.decoder.stats().replayed, 0u);
}

TEST(MavSignedFrames, ANewStreamMoreThanAMinuteBehindIsRejected) {
  SignedLink link(testKey(1));
  link.senderWall = k2025 - 61 * kSecond;
  EXPECT_TRUE(link.decoder.push(link.encoder.encode(MissionItemReached{1})).empty());
  EXPECT_EQ(link.decoder.stats().staleTimestamp, 1u);
  link.senderWall = k2025 - 59 * kSecond;  // the sender's clock corrected
  EXPECT_EQ(link.decoder.push(link.encoder.encode(MissionItemReached{2})).size(), 1u);
}

TEST(MavSignedFrames, TheReceiversClockFollowsVerifiedTimestamps) {
  SignedLink link(testKey(1));
  link.senderWall = k2025 + 600 * kSecond;  // the sender ten minutes ahead
  ASSERT_EQ(link.decoder.push(link.encoder.encode(MissionItemReached{1})).size(), 1u);
  EXPECT_EQ(link.receiverClock.now(), k2025 + 600 * kSecond);
  EXPECT_GT(link.receiverClock.next(), k2025 + 600 * kSecond);
  // A forged frame from further ahead moves nothing.
  link.senderWall = k2025 + 3600 * kSecond;
  Bytes forged = link.encoder.encode(MissionItemReached{2});
  testing::forgePayload(forged, 0);
  EXPECT_TRUE(link.decoder.push(forged).empty());
  EXPECT_LT(link.receiverClock.now(), k2025 + 601 * kSecond);
}

// RADIO_STATUS (109) by hand: the subset does not hold it (CRC_EXTRA 185, from common.xml).
Bytes radioStatusFrame() {
  Bytes f = {kMagicV2, 9, 0,   0,   0,  51, 68, kRadioStatusId, 0, 0, 200, 0,
             1,        0, 180, 170, 90, 40, 30};
  f.resize(f.size() + 2);
  testing::resealCrc(f, 0, 185);
  return f;
}

TEST(MavSignedFrames, WithAKeyUnsignedFramesAreDroppedExceptRadioStatus) {
  SignedLink link(testKey(1));
  FrameEncoder unsignedEncoder(1, 1);
  Bytes stream = unsignedEncoder.encode(Heartbeat{});
  const Bytes radio = radioStatusFrame();
  stream.insert(stream.end(), radio.begin(), radio.end());
  const Bytes good = link.encoder.encode(MissionItemReached{9});
  stream.insert(stream.end(), good.begin(), good.end());
  const std::vector<Frame> frames = link.decoder.push(stream);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].msgid, kRadioStatusId);
  EXPECT_EQ(frames[0].sysid, 51);
  EXPECT_TRUE(decodeMessage(frames[1]) == std::optional<Message>(MissionItemReached{9}));
  EXPECT_EQ(link.decoder.stats().unsignedDropped, 1u);
  EXPECT_EQ(link.decoder.stats().bytesDiscarded, 0u);
}

TEST(MavSignedFrames, WithoutAKeySignedFramesAreDropped) {
  SignedLink link(testKey(1));
  FrameDecoder plain;  // the default: no key
  FrameEncoder unsignedEncoder(1, 1);
  Bytes stream = link.encodeAll({MissionItemReached{1}});
  const Bytes next = unsignedEncoder.encode(MissionItemReached{2});
  stream.insert(stream.end(), next.begin(), next.end());
  EXPECT_TRUE(decodeAll(plain.push(stream)) == (std::vector<Message>{MissionItemReached{2}}));
  EXPECT_EQ(plain.stats().signedDropped, 1u);
  EXPECT_EQ(plain.stats().signedFrames, 0u);
  EXPECT_EQ(plain.stats().bytesDiscarded, 0u);
  // Turning verification off again is the same.
  link.decoder.setVerification(std::nullopt, nullptr);
  EXPECT_TRUE(link.decoder.push(link.encodeAll({MissionItemReached{3}})).empty());
  EXPECT_EQ(link.decoder.stats().signedDropped, 1u);
  link.encoder.clearSigning();
  EXPECT_EQ(link.decoder.push(link.encodeAll({MissionItemReached{4}})).size(), 1u);
}

TEST(MavSignedFrames, ResynchronisesAsWithoutSigningOneByteAtATimeAndAfterGarbage) {
  SignedLink link(testKey(1));
  const std::vector<Message> messages = testing::sampleMessages();
  Random random(7);
  Bytes stream;
  for (const Message& m : messages) {
    for (int i = 0; i < 40; ++i)  // garbage full of magic bytes between the frames
      stream.push_back(random() % 3 == 0 ? kMagicV2 : static_cast<std::uint8_t>(random() % 256));
    link.encoder.encode(m, stream);
  }
  FrameDecoder whole;
  whole.setVerification(testKey(1), &link.receiverClock);
  EXPECT_TRUE(decodeAll(whole.push(stream)) == messages);
  FrameDecoder bytewise;
  SigningClock bytewiseClock([] { return k2025; });
  bytewise.setVerification(testKey(1), &bytewiseClock);
  std::vector<Frame> frames;
  for (const std::uint8_t b : stream)
    for (Frame& f : bytewise.push(std::span(&b, 1)))
      frames.push_back(std::move(f));
  EXPECT_TRUE(decodeAll(frames) == messages);
  EXPECT_EQ(bytewise.stats().badSignature + bytewise.stats().replayed, 0u);
}

TEST(MavSignedFrames, AKeyWithoutAClockIsAProgrammingError) {
  FrameEncoder encoder(1, 1);
  FrameDecoder decoder;
  EXPECT_THROW(encoder.setSigning(testKey(1), 0, nullptr), std::invalid_argument);
  EXPECT_THROW(decoder.setVerification(testKey(1), nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace bd::mav
