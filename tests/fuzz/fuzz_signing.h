// SPDX-License-Identifier: MIT
// The key and clock of the frame decoder fuzz target's signed path, shared with make_seeds.cpp so
// that its signed seeds verify (and the fuzzer starts from frames the decoder accepts).
#pragma once

#include "planner/link/signing.h"

namespace bd::fuzz {

inline mav::SigningKey signingFuzzKey() {
  std::array<std::uint8_t, mav::SigningKey::kSize> bytes{};
  for (std::size_t i = 0; i < bytes.size(); ++i)
    bytes[i] = static_cast<std::uint8_t>(0xA5 ^ (31 * i));
  return mav::SigningKey(bytes);
}

// The receiving decoder's wall clock, and the sending encoder's at the seeds: 2025-01-01 UTC.
inline constexpr mav::SigningTime kSigningFuzzTime = 31'561'920'000'000;

}  // namespace bd::fuzz
