// SPDX-License-Identifier: MIT
// A monotone radix heap (Ahuja, Mehlhorn, Orlin and Tarjan 1990) for Dijkstra-like floods whose
// keys never fall below the last one popped: keys are doubles mapped to order-preserving 64-bit
// integers, bucket i holds the keys that first differ from the last popped key in bit i - 1. A pop
// redistributes one bucket at most; each entry moves at most 64 times, usually a few. The fill's
// drain-safe flood pops in the same key order as with std::priority_queue (ties in any order: the
// flood's result does not depend on it; fill_test compares it with the binary-heap reference).
#pragma once

#include <array>
#include <bit>
#include <cassert>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace bd {

class RadixHeap {
 public:
  // Order-preserving: a < b (not NaN) iff key(a) < key(b).
  static std::uint64_t key(double v) {
    const auto bits = std::bit_cast<std::uint64_t>(v);
    return (bits >> 63) ? ~bits : bits | (std::uint64_t{1} << 63);
  }
  static double value(std::uint64_t k) {
    return std::bit_cast<double>((k >> 63) ? k & ~(std::uint64_t{1} << 63) : ~k);
  }

  bool empty() const { return m_size == 0; }
  std::size_t size() const { return m_size; }

  // `v` must not be below the last popped value.
  void push(double v, int item) {
    const std::uint64_t k = key(v);
    assert(k >= m_last);
    m_buckets[bucketOf(k)].emplace_back(k, item);
    ++m_size;
  }

  // The entry with the least value (one of them, on ties).
  std::pair<double, int> pop() {
    if (m_buckets[0].empty())
      redistribute();
    const auto [k, item] = m_buckets[0].back();
    m_buckets[0].pop_back();
    --m_size;
    return {value(k), item};
  }

 private:
  int bucketOf(std::uint64_t k) const {
    return k == m_last ? 0 : 64 - std::countl_zero(k ^ m_last);
  }
  // Empties the first non-empty bucket into the lower ones around its least key.
  void redistribute() {
    std::size_t i = 1;
    while (m_buckets[i].empty())
      ++i;
    std::uint64_t least = std::numeric_limits<std::uint64_t>::max();
    for (const auto& e : m_buckets[i])
      least = std::min(least, e.first);
    m_last = least;
    for (const auto& e : m_buckets[i])
      m_buckets[bucketOf(e.first)].push_back(e);
    m_buckets[i].clear();
  }

  std::array<std::vector<std::pair<std::uint64_t, int>>, 65> m_buckets;
  std::uint64_t m_last = 0;
  std::size_t m_size = 0;
};

}  // namespace bd
