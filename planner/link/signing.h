// SPDX-License-Identifier: MIT
// MAVLink 2 message signing (https://mavlink.io/en/guide/message_signing.html): the secret key and
// its files, the signature of a frame, the signing timestamp that never goes backwards, and the
// per-stream replay rule. FrameEncoder::setSigning and FrameDecoder::setVerification use them.
// SHA-256 and the random bytes are OpenSSL's (libcrypto); nothing here reads a real clock except
// wallSigningTime().
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>

namespace bd::mav {

using Sha256Digest = std::array<std::uint8_t, 32>;
Sha256Digest sha256(std::span<const std::uint8_t> bytes);  // OpenSSL's EVP SHA-256

// The 32-byte secret both ends of a link hold. Wiped from memory when destroyed.
class SigningKey {
 public:
  static constexpr std::size_t kSize = 32;
  explicit SigningKey(const std::array<std::uint8_t, kSize>& bytes);
  SigningKey(const SigningKey&) = default;
  SigningKey& operator=(const SigningKey&) = default;
  ~SigningKey();
  const std::array<std::uint8_t, kSize>& bytes() const { return m_bytes; }
  std::string hex() const;  // 64 lower-case hex digits: the key file's text

 private:
  std::array<std::uint8_t, kSize> m_bytes;
};

// The key of a passphrase: SHA-256 of its UTF-8 bytes, as the signing guide suggests for a
// ground station. The same derivation, checked in their source:
//   MAVProxy, MAVProxy/modules/mavproxy_signing.py, SigningModule.passphrase_to_key
//     (hashlib sha256 of the passphrase);
//   QGroundControl up to its Signing/ rewrite, src/MAVLink/MAVLinkSigning.cc, _setSigningKey
//     (QCryptographicHash::hash(key, Sha256) of the settings' mavlink2SigningKey text);
//   node-mavlink, MavLinkPacketSignature.key (sha256; "matches the way Mission Planner creates
//     keys").
// QGroundControl's current src/MAVLink/Signing/MAVLinkSigningKeys.cc (MAVLinkSigningKeys::addKey)
// derives PBKDF2-HMAC-SHA256 (600,000 rounds, salt "QGroundControl-MAVLink-Signing-v1") instead:
// a passphrase typed there gives another key; exchange the 64-hex-digit key (its addRawKey,
// keyHexByName) with it. An empty passphrase is refused (InputError).
SigningKey keyFromPassphrase(std::string_view utf8Passphrase);

// Key files hold 64 hex digits (either case: the text QGroundControl's raw keys use), optionally
// followed by white space (a final newline); nothing else. A file that anyone but its owner may
// read or write (mode & 077) is refused before it is read:
//   "F: the signing key is readable by others (mode 0644): chmod 600 F".
// All failures are InputError naming the file.
SigningKey readKeyFile(const std::string& path);
// A new random key (OpenSSL's RAND_bytes), written as 64 hex digits and a newline to a file
// created with mode 0600 and fsynced under a temporary name, then linked into place: `path` appears
// whole or not at all, and an existing file is never replaced (InputError: a key in use would be
// lost). Returns the key.
SigningKey writeNewKeyFile(const std::string& path);

// Signing time: 10 us units since 2015-01-01 00:00:00 UTC (48 bits on the wire; they last until
// 2104).
using SigningTime = std::uint64_t;
inline constexpr SigningTime kSigningTicksPerSecond = 100'000;
inline constexpr std::int64_t kSigningEpochUnixSeconds = 1'420'070'400;  // 2015-01-01 UTC
SigningTime signingTimeFromUnixMicros(std::int64_t unixMicros);          // before 2015: 0
SigningTime wallSigningTime();  // the system clock, now: the one real clock read here

// The timestamp this end signs with. next() = max(now, last + 1), where `last` is the last
// timestamp issued or observed (a verified incoming one, as the guide says: ours never falls
// behind the link's). With a state file it never goes backwards across a restart either, even
// one with an earlier wall clock or after a crash: before issuing a timestamp beyond the value
// stored there, it stores that timestamp plus kReservation (one write per 10 s of signing time),
// and it starts at the stored value. A restart within the reservation thus starts up to 10 s
// ahead of the wall clock, which receivers accept (only a timestamp behind is refused). The file
// holds one decimal number and a newline, written atomically (rename); the guide's two-slot trick
// for flash storage is not needed. The time source is passed in: `wallSigningTime` in the
// product, a fake in the tests. One clock per key and state file, shared by the encoder and the
// decoder of a link, used from one thread (not synchronised); neither copied nor moved (they
// point to it).
class SigningClock {
 public:
  using Source = std::function<SigningTime()>;
  static constexpr SigningTime kReservation = 10 * kSigningTicksPerSecond;

  explicit SigningClock(Source now);  // in memory only: a restart starts at the wall clock
  SigningClock(const SigningClock&) = delete;
  SigningClock& operator=(const SigningClock&) = delete;
  // Reads the state file (a missing one is a first start) and stores the first reservation; a
  // corrupt or unwritable file is an InputError naming it.
  SigningClock(Source now, std::string statePath);

  SigningTime next();                  // the timestamp of a frame about to be sent
  void observe(SigningTime incoming);  // a verified incoming frame's timestamp
  SigningTime now() const;  // max(the source's time, last): "our clock" for the replay rule
  // The last failure to store a reservation (the disk full, say), empty when none. next() goes on
  // issuing (the link must keep working) and tries again at the next reservation.
  const std::string& persistError() const { return m_persistError; }

 private:
  void reserve(SigningTime upTo);

  Source m_source;
  std::string m_statePath;     // empty: in memory only
  SigningTime m_last = 0;      // the last timestamp issued or observed
  SigningTime m_reserved = 0;  // issued timestamps up to this one are covered by the state file
  std::string m_persistError;
};

// The replay rule, per stream = (link id, sysid, compid) of the incoming signed frames, for frames
// whose signature verified: a timestamp not newer than its stream's last is a replay; a stream not
// seen yet is accepted only if its timestamp is at most one minute behind our clock (ahead is
// fine: only a key holder can sign, and the spec and the C library accept it). An accepted
// timestamp becomes its stream's last. The C library's mavlink_signature_check applies the same
// rules (streams kept until the decoder's verification is set again).
class ReplayGuard {
 public:
  enum class Verdict { Fresh, Replayed, TooOld };
  static constexpr SigningTime kNewStreamWindow = 60 * kSigningTicksPerSecond;

  Verdict accept(std::uint8_t linkId, std::uint8_t sysid, std::uint8_t compid,
                 SigningTime timestamp, SigningTime ourNow);
  void clear() { m_last.clear(); }

 private:
  std::unordered_map<std::uint32_t, SigningTime> m_last;  // key: linkId << 16 | sysid << 8 | compid
};

// The 13-byte signature block of a frame: link id, timestamp (6 bytes, little endian), then the
// first 6 bytes of SHA-256(key + frame + link id + timestamp), where `frame` is the 10 header
// bytes (magic .. msgid, incompat flag 0x01 already set), the payload as sent and the 2 CRC bytes.
inline constexpr std::size_t kSignatureBlockLength = 13;
std::array<std::uint8_t, kSignatureBlockLength> signatureBlock(const SigningKey& key,
                                                               std::span<const std::uint8_t> frame,
                                                               std::uint8_t linkId,
                                                               SigningTime timestamp);
// Whether `signedFrame` (frame + its 13-byte block) carries a signature made with `key`
// (compared in constant time).
bool signatureMatches(const SigningKey& key, std::span<const std::uint8_t> signedFrame);
SigningTime signatureTimestamp(
    std::span<const std::uint8_t> signedFrame);  // bytes 1..6 of the block

}  // namespace bd::mav
