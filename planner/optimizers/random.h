// SPDX-License-Identifier: MIT
// The optimizers' random source: xoshiro256** (Blackman and Vigna, "Scrambled linear pseudorandom
// number generators", 2021), seeded through splitmix64 as its authors recommend. A
// UniformRandomBitGenerator, so the standard distributions take it. The optimizers draw a dozen
// numbers per candidate; with std::mt19937_64 the generator was about half of the planner's time on
// the paper maps. Same seed, same sequence, on every machine.
#pragma once

#include <array>
#include <cstdint>

namespace bd {

class Random {
 public:
  using result_type = std::uint64_t;

  explicit Random(std::uint64_t seed = 1) {
    for (auto& word : m_state) {  // splitmix64
      seed += 0x9e3779b97f4a7c15ULL;
      std::uint64_t z = seed;
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
      word = z ^ (z >> 31);
    }
  }
  // A generator in a given state (the reference implementation's test vectors start from one).
  static Random fromState(const std::array<std::uint64_t, 4>& state) {
    Random r;
    r.m_state = state;
    return r;
  }

  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type(0); }

  result_type operator()() {
    auto& s = m_state;
    const std::uint64_t result = rotl(s[1] * 5, 7) * 9;
    const std::uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 45);
    return result;
  }

  // Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>((*this)() >> 11) * 0x1.0p-53; }

  // Uniform in [0, n) for n >= 1, by rejection (no modulo bias): unlike
  // std::uniform_int_distribution, the same numbers with every standard library.
  std::uint64_t below(std::uint64_t n) {
    const std::uint64_t rejectBelow = (0 - n) % n;  // 2^64 mod n: the incomplete last run
    for (;;) {
      const std::uint64_t x = (*this)();
      if (x >= rejectBelow)
        return x % n;
    }
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::array<std::uint64_t, 4> m_state{};
};

}  // namespace bd
