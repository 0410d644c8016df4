// SPDX-License-Identifier: MIT
// Small helpers for the transport tests: collecting what a transport receives, waiting on a
// condition with the event loop running, seeded test bytes.
#pragma once

#include <QByteArray>
#include <QEventLoop>
#include <QObject>
#include <QTimer>
#include <cstdint>

#include "transport/transport.h"

namespace bd::test {

// Generous: the machine is shared; the waits end as soon as the condition holds.
inline constexpr int kWaitMs = 10000;

// Everything `transport` has received since construction.
class ByteSink : public QObject {
 public:
  explicit ByteSink(Transport& transport) {
    connect(&transport, &Transport::bytesReceived, this,
            [this](const QByteArray& bytes) { m_bytes += bytes; });
  }
  const QByteArray& bytes() const { return m_bytes; }
  void clear() { m_bytes.clear(); }

 private:
  QByteArray m_bytes;
};

// Runs the event loop until `condition()` holds or the timeout passes; true when it holds.
// (QTest::qWaitFor sleeps 10 ms between event batches, which would add 10 ms to every hop of a
// request and its answer; this loop keeps handling events and checks every millisecond.)
template <typename Condition>
bool waitFor(Condition condition, int timeoutMs = kWaitMs) {
  if (condition())
    return true;
  QEventLoop loop;
  QTimer check;
  check.setInterval(1);
  QObject::connect(&check, &QTimer::timeout, &loop, [&] {
    if (condition())
      loop.quit();
  });
  QTimer deadline;
  deadline.setSingleShot(true);
  QObject::connect(&deadline, &QTimer::timeout, &loop, &QEventLoop::quit);
  check.start();
  deadline.start(timeoutMs);
  loop.exec();
  return condition();
}

// `size` bytes from a small seeded generator (splitmix64), every byte value likely.
inline QByteArray seededBytes(qsizetype size, std::uint64_t seed) {
  QByteArray bytes(size, Qt::Uninitialized);
  for (qsizetype i = 0; i < size; ++i) {
    seed += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = seed;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    bytes[i] = static_cast<char>(z ^ (z >> 31));
  }
  return bytes;
}

}  // namespace bd::test
