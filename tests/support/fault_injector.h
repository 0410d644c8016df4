// SPDX-License-Identifier: MIT
// One direction of a faulty link, for tests and the Qt relay (Qt-free): drops, corrupts (one random
// bit flipped), duplicates single bytes, and drops, duplicates, delays whole MAVLink frames (found
// by their magic 0xFD / 0xFE and length; anything else passes through as loose bytes). Seeded with
// the product's own generator (planner/optimizers/random.h): same seed and input, same output.
#pragma once

#include <cstdint>
#include <deque>
#include <span>
#include <vector>

#include "planner/link/link_clock.h"
#include "planner/optimizers/random.h"

namespace bd {

using mav::Millis;

// Probabilities in [0, 1]. Frame faults are decided first, on the bytes as they came in; byte
// faults then act on every byte that goes out (frames and loose bytes alike).
struct FaultRates {
  double corruptByte = 0, dropByte = 0, duplicateByte = 0;
  double dropFrame = 0, duplicateFrame = 0, delayFrame = 0;
  Millis delay = 0;  // how long a delayed frame is held back
};

class FaultInjector {
 public:
  FaultInjector(FaultRates rates, std::uint64_t seed);

  // The bytes to deliver now. An incomplete frame at the end is held until the rest comes in.
  std::vector<std::uint8_t> process(std::span<const std::uint8_t> in, Millis now);
  // Delayed frames now due, in the order they were delayed.
  std::vector<std::uint8_t> release(Millis now);
  // Everything held back (an incomplete frame, delayed frames), as it is.
  std::vector<std::uint8_t> flush();

  struct Counts {
    std::uint64_t bytesCorrupted = 0, bytesDropped = 0, bytesDuplicated = 0;
    std::uint64_t framesDropped = 0, framesDuplicated = 0, framesDelayed = 0;
    std::uint64_t framesSeen = 0;  // whole frames found in the input
  };
  const Counts& counts() const { return m_counts; }

 private:
  struct Delayed {
    Millis due = 0;
    std::vector<std::uint8_t> frame;
  };
  void frameFaults(std::span<const std::uint8_t> frame, Millis now, std::vector<std::uint8_t>& out);
  // Byte faults, then out (not named emit: that is a Qt macro).
  void pass(std::span<const std::uint8_t> bytes, std::vector<std::uint8_t>& out);
  bool chance(double rate);

  FaultRates m_rates;
  Random m_random;
  Counts m_counts;
  std::vector<std::uint8_t> m_pending;  // input not yet passed on (an incomplete frame)
  std::deque<Delayed> m_delayed;
};

}  // namespace bd
