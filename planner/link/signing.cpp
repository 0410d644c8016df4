// SPDX-License-Identifier: MIT
#include "planner/link/signing.h"

#include <fcntl.h>
#include <openssl/crypto.h>
#include <openssl/evp.h>
#include <openssl/rand.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

#include "planner/core/input_error.h"
#include "planner/map/atomic_file.h"

namespace bd::mav {

namespace {

constexpr std::size_t kSignatureHashLength = 6;  // the first 48 bits of the SHA-256

std::string errnoText() {
  return std::strerror(errno);
}

std::string octalMode(mode_t mode) {
  char text[8];
  std::snprintf(text, sizeof text, "%04o", static_cast<unsigned>(mode & 07777));
  return text;
}

int hexValue(char c) {
  if (c >= '0' && c <= '9')
    return c - '0';
  if (c >= 'a' && c <= 'f')
    return c - 'a' + 10;
  if (c >= 'A' && c <= 'F')
    return c - 'A' + 10;
  return -1;
}

SigningKey parseKeyText(const std::string& path, std::string text) {
  const auto end = std::find_if_not(text.rbegin(), text.rend(), [](unsigned char c) {
                     return std::isspace(c);
                   }).base();
  text.erase(end, text.end());
  const std::string expected = ": not a signing key: expected 64 hex digits (32 bytes)";
  if (text.size() != 2 * SigningKey::kSize)
    throw InputError(path + expected + ", found " + std::to_string(text.size()) + " characters");
  std::array<std::uint8_t, SigningKey::kSize> bytes{};
  for (std::size_t i = 0; i < text.size(); ++i) {
    const int v = hexValue(text[i]);
    if (v < 0)
      throw InputError(path + expected + ", found a non-hex character at " + std::to_string(i + 1));
    bytes[i / 2] = static_cast<std::uint8_t>(bytes[i / 2] << 4 | v);
  }
  SigningKey key(bytes);
  OPENSSL_cleanse(bytes.data(), bytes.size());
  OPENSSL_cleanse(text.data(), text.size());
  return key;
}

std::string temporaryKeyName(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  return path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

// Writes `text` to a new file `tmp` with mode 0600 (whatever the umask), fsynced; an error text,
// empty on success (then `tmp` exists).
std::string writeOwnerOnly(const std::string& tmp, const std::string& text) {
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0)
    return errnoText();
  std::string error;
  if (::fchmod(fd, 0600) != 0)
    error = errnoText();
  for (std::size_t done = 0; error.empty() && done < text.size();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno != EINTR)
      error = errnoText();
    done += n > 0 ? static_cast<std::size_t>(n) : 0;
  }
  if (error.empty() && ::fsync(fd) != 0)
    error = errnoText();
  if (::close(fd) != 0 && error.empty())
    error = errnoText();
  if (!error.empty())
    ::unlink(tmp.c_str());
  return error;
}

void putLittleEndian48(std::uint8_t* out, SigningTime t) {
  for (int i = 0; i < 6; ++i)
    out[i] = static_cast<std::uint8_t>(t >> (8 * i));
}

}  // namespace

Sha256Digest sha256(std::span<const std::uint8_t> bytes) {
  Sha256Digest digest{};
  unsigned int length = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), digest.data(), &length, EVP_sha256(), nullptr) != 1 ||
      length != digest.size())
    throw std::runtime_error("OpenSSL's SHA-256 failed");
  return digest;
}

SigningKey::SigningKey(const std::array<std::uint8_t, kSize>& bytes) : m_bytes(bytes) {}

SigningKey::~SigningKey() {
  OPENSSL_cleanse(m_bytes.data(), m_bytes.size());
}

std::string SigningKey::hex() const {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string text;
  for (const std::uint8_t b : m_bytes) {
    text += kDigits[b >> 4];
    text += kDigits[b & 0xF];
  }
  return text;
}

SigningKey keyFromPassphrase(std::string_view utf8Passphrase) {
  if (utf8Passphrase.empty())
    throw InputError("an empty passphrase gives no signing key");
  Sha256Digest digest = sha256(std::span(
      reinterpret_cast<const std::uint8_t*>(utf8Passphrase.data()), utf8Passphrase.size()));
  SigningKey key(digest);
  OPENSSL_cleanse(digest.data(), digest.size());
  return key;
}

SigningKey readKeyFile(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
    throw InputError(path + ": cannot read the signing key (" + errnoText() + ")");
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw InputError(path + ": cannot read the signing key (not a regular file)");
  }
  // Checked on the open file, before a byte is read: the file read is the file checked.
  if ((st.st_mode & 077) != 0) {
    ::close(fd);
    throw InputError(path + ": the signing key is readable by others (mode " +
                     octalMode(st.st_mode) + "): chmod 600 " + path);
  }
  std::string text;
  char chunk[256];
  for (ssize_t n; (n = ::read(fd, chunk, sizeof chunk)) != 0 && text.size() < 4096;) {
    if (n < 0 && errno == EINTR)
      continue;
    if (n < 0) {
      const std::string error = errnoText();
      ::close(fd);
      throw InputError(path + ": cannot read the signing key (" + error + ")");
    }
    text.append(chunk, static_cast<std::size_t>(n));
  }
  OPENSSL_cleanse(chunk, sizeof chunk);
  ::close(fd);
  return parseKeyText(path, std::move(text));
}

SigningKey writeNewKeyFile(const std::string& path) {
  std::array<std::uint8_t, SigningKey::kSize> bytes{};
  if (RAND_bytes(bytes.data(), static_cast<int>(bytes.size())) != 1)
    throw InputError(path + ": cannot make a signing key (OpenSSL has no random source)");
  const SigningKey key(bytes);
  OPENSSL_cleanse(bytes.data(), bytes.size());
  std::string text = key.hex() + "\n";
  const std::string tmp = temporaryKeyName(path);
  const std::string error = writeOwnerOnly(tmp, text);
  OPENSSL_cleanse(text.data(), text.size());
  if (!error.empty())
    throw InputError(path + ": cannot write the signing key (" + error + ")");
  // link() does not replace an existing file (rename would): a key in use is never lost.
  const int linkErrno = ::link(tmp.c_str(), path.c_str()) == 0 ? 0 : errno;
  ::unlink(tmp.c_str());
  if (linkErrno == EEXIST)
    throw InputError(path +
                     ": a file is already there: the key in use is kept (move it away to "
                     "make a new one)");
  if (linkErrno != 0)
    throw InputError(path + ": cannot write the signing key (" + std::strerror(linkErrno) + ")");
  return key;
}

SigningTime signingTimeFromUnixMicros(std::int64_t unixMicros) {
  const std::int64_t since2015 = unixMicros - kSigningEpochUnixSeconds * 1'000'000;
  return since2015 <= 0 ? 0 : static_cast<SigningTime>(since2015 / 10);
}

SigningTime wallSigningTime() {
  using namespace std::chrono;
  return signingTimeFromUnixMicros(
      duration_cast<microseconds>(system_clock::now().time_since_epoch()).count());
}

SigningClock::SigningClock(Source now) : m_source(std::move(now)) {}

SigningClock::SigningClock(Source now, std::string statePath)
    : m_source(std::move(now)), m_statePath(std::move(statePath)) {
  std::ifstream in(m_statePath);
  std::error_code ec;
  if (!in && std::filesystem::exists(m_statePath, ec))  // there but unreadable: not a first start
    throw InputError(m_statePath + ": cannot read the signing timestamp");
  if (in) {
    const std::string text{std::istreambuf_iterator<char>(in), {}};
    const auto end = text.find_last_not_of(" \t\r\n");
    const char* first = text.data();
    const char* last = text.data() + (end == std::string::npos ? 0 : end + 1);
    SigningTime stored = 0;
    const auto [ptr, ec] = std::from_chars(first, last, stored);
    if (first == last || ec != std::errc() || ptr != last)
      throw InputError(m_statePath +
                       ": not a signing timestamp (one decimal number expected); remove the file "
                       "only if no frame was signed with this key at a later time");
    m_last = m_reserved = stored;
  }
  reserve(std::max(m_source(), m_last + 1));
  if (!m_persistError.empty())
    throw InputError(m_statePath + ": cannot store the signing timestamp (" + m_persistError + ")");
}

SigningTime SigningClock::now() const {
  return std::max(m_source(), m_last);
}

SigningTime SigningClock::next() {
  const SigningTime t = std::max(m_source(), m_last + 1);
  if (!m_statePath.empty() && t > m_reserved)
    reserve(t);
  m_last = t;
  return t;
}

void SigningClock::observe(SigningTime incoming) {
  m_last = std::max(m_last, incoming);
}

void SigningClock::reserve(SigningTime upTo) {
  const SigningTime reserved = upTo + kReservation;
  try {
    writeFileAtomically(m_statePath, std::to_string(reserved) + "\n");
    m_persistError.clear();
  } catch (const InputError& e) {
    m_persistError = e.what();
  }
  m_reserved = reserved;  // on failure too: the next try is one reservation later, not every frame
}

ReplayGuard::Verdict ReplayGuard::accept(std::uint8_t linkId, std::uint8_t sysid,
                                         std::uint8_t compid, SigningTime timestamp,
                                         SigningTime ourNow) {
  const std::uint32_t stream = std::uint32_t{linkId} << 16 | std::uint32_t{sysid} << 8 | compid;
  const auto last = m_last.find(stream);
  if (last == m_last.end()) {
    if (timestamp + kNewStreamWindow < ourNow)
      return Verdict::TooOld;
    m_last.emplace(stream, timestamp);
    return Verdict::Fresh;
  }
  if (timestamp <= last->second)
    return Verdict::Replayed;
  last->second = timestamp;
  return Verdict::Fresh;
}

std::array<std::uint8_t, kSignatureBlockLength> signatureBlock(const SigningKey& key,
                                                               std::span<const std::uint8_t> frame,
                                                               std::uint8_t linkId,
                                                               SigningTime timestamp) {
  std::array<std::uint8_t, kSignatureBlockLength> block{};
  block[0] = linkId;
  putLittleEndian48(block.data() + 1, timestamp);
  std::vector<std::uint8_t> input(key.bytes().begin(), key.bytes().end());
  input.insert(input.end(), frame.begin(), frame.end());
  input.insert(input.end(), block.begin(), block.begin() + 7);
  Sha256Digest digest = sha256(input);
  OPENSSL_cleanse(input.data(), input.size());
  std::copy_n(digest.begin(), kSignatureHashLength, block.begin() + 7);
  return block;
}

bool signatureMatches(const SigningKey& key, std::span<const std::uint8_t> signedFrame) {
  if (signedFrame.size() < kSignatureBlockLength)
    return false;
  const std::size_t blockAt = signedFrame.size() - kSignatureBlockLength;
  const auto block = signedFrame.subspan(blockAt);
  const auto expected =
      signatureBlock(key, signedFrame.first(blockAt), block[0], signatureTimestamp(signedFrame));
  return CRYPTO_memcmp(expected.data() + 7, block.data() + 7, kSignatureHashLength) == 0;
}

SigningTime signatureTimestamp(std::span<const std::uint8_t> signedFrame) {
  const auto block = signedFrame.last(kSignatureBlockLength);
  SigningTime timestamp = 0;
  for (std::size_t i = 6; i >= 1; --i)
    timestamp = timestamp << 8 | block[i];
  return timestamp;
}

}  // namespace bd::mav
