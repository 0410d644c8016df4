// SPDX-License-Identifier: MIT
#include "tests/support/fault_injector.h"

#include <cstddef>

namespace bd {
namespace {

constexpr std::uint8_t kMagicV2 = 0xFD;
constexpr std::uint8_t kMagicV1 = 0xFE;
constexpr std::uint8_t kIncompatSigned = 0x01;

// The length of the frame starting at bytes[0] (a magic byte), 0 when not all of its header is in
// yet. v2: magic, len, incompat, compat, seq, sys, comp, msgid x3, payload, crc x2, [signature 13].
// v1: magic, len, seq, sys, comp, msgid, payload, crc x2.
std::size_t frameLength(std::span<const std::uint8_t> bytes) {
  if (bytes[0] == kMagicV1)
    return bytes.size() < 2 ? 0 : 8 + std::size_t{bytes[1]};
  if (bytes.size() < 3)
    return 0;
  return 12 + std::size_t{bytes[1]} + ((bytes[2] & kIncompatSigned) ? 13 : 0);
}

}  // namespace

FaultInjector::FaultInjector(FaultRates rates, std::uint64_t seed)
    : m_rates(rates), m_random(seed) {}

std::vector<std::uint8_t> FaultInjector::process(std::span<const std::uint8_t> in, Millis now) {
  m_pending.insert(m_pending.end(), in.begin(), in.end());
  std::vector<std::uint8_t> out;
  const std::span<const std::uint8_t> bytes(m_pending);
  std::size_t i = 0;
  while (i < bytes.size()) {
    if (bytes[i] != kMagicV2 && bytes[i] != kMagicV1) {
      pass(bytes.subspan(i, 1), out);  // a loose byte: garbage between frames
      ++i;
      continue;
    }
    const std::size_t length = frameLength(bytes.subspan(i));
    if (length == 0 || i + length > bytes.size())
      break;  // the rest comes with the next call
    frameFaults(bytes.subspan(i, length), now, out);
    i += length;
  }
  m_pending.erase(m_pending.begin(), m_pending.begin() + static_cast<std::ptrdiff_t>(i));
  return out;
}

std::vector<std::uint8_t> FaultInjector::release(Millis now) {
  std::vector<std::uint8_t> out;
  while (!m_delayed.empty() && m_delayed.front().due <= now) {
    pass(m_delayed.front().frame, out);
    m_delayed.pop_front();
  }
  return out;
}

std::vector<std::uint8_t> FaultInjector::flush() {
  std::vector<std::uint8_t> out;
  for (const Delayed& d : m_delayed)
    out.insert(out.end(), d.frame.begin(), d.frame.end());
  m_delayed.clear();
  out.insert(out.end(), m_pending.begin(), m_pending.end());
  m_pending.clear();
  return out;
}

void FaultInjector::frameFaults(std::span<const std::uint8_t> frame, Millis now,
                                std::vector<std::uint8_t>& out) {
  ++m_counts.framesSeen;
  if (chance(m_rates.dropFrame)) {
    ++m_counts.framesDropped;
    return;
  }
  if (chance(m_rates.delayFrame)) {
    ++m_counts.framesDelayed;
    m_delayed.push_back({now + m_rates.delay, {frame.begin(), frame.end()}});
    return;
  }
  pass(frame, out);
  if (chance(m_rates.duplicateFrame)) {
    ++m_counts.framesDuplicated;
    pass(frame, out);
  }
}

void FaultInjector::pass(std::span<const std::uint8_t> bytes, std::vector<std::uint8_t>& out) {
  for (std::uint8_t byte : bytes) {
    if (chance(m_rates.dropByte)) {
      ++m_counts.bytesDropped;
      continue;
    }
    if (chance(m_rates.corruptByte)) {
      byte ^= static_cast<std::uint8_t>(1u << (m_random() >> 61));  // one of the 8 bits
      ++m_counts.bytesCorrupted;
    }
    out.push_back(byte);
    if (chance(m_rates.duplicateByte)) {
      ++m_counts.bytesDuplicated;
      out.push_back(byte);
    }
  }
}

bool FaultInjector::chance(double rate) {
  return rate > 0.0 && m_random.uniform() < rate;
}

}  // namespace bd
