// SPDX-License-Identifier: MIT
// Test support: a relay between two transports (e.g. two pseudo-terminal masters, so that two
// serial ports talk as over one cable) that injects faults per direction (FaultInjector) and paces
// the bytes to a baud rate (10 bits per byte, as 8N1 on a real line) with a timer.
#pragma once

#include <QByteArray>
#include <QElapsedTimer>
#include <QObject>
#include <QSocketNotifier>
#include <QTimer>
#include <array>
#include <cstdint>
#include <optional>

#include "tests/support/fault_injector.h"
#include "transport/transport.h"

namespace bd::test {

class FaultRelay : public QObject {
 public:
  enum Direction { AToB = 0, BToA = 1 };

  FaultRelay(Transport& a, Transport& b, QObject* parent = nullptr);
  ~FaultRelay() override;

  // Faults for one direction (seeded); without a call the direction passes bytes unchanged.
  void setFaults(Direction direction, const FaultRates& rates, std::uint64_t seed);
  // Paces both directions to `baud` (bytes leave at baud / 10 per second); 0: as fast as they come.
  void setBaud(int baud);
  // A dead link: everything sent either way is dropped (queued bytes included) while true.
  void setDead(bool dead);

  // Bytes delivered to the far side so far in one direction.
  qint64 delivered(Direction direction) const { return m_lanes[direction].delivered; }
  // The direction's injector counts; nullptr when it has no faults.
  const FaultInjector::Counts* faultCounts(Direction direction) const;
  // true when nothing is queued or held back in either direction.
  bool idle() const;

 private:
  struct Lane {
    Transport* to = nullptr;
    std::optional<FaultInjector> faults;
    QByteArray queue;        // after the faults, waiting for the line
    double lineStart = 0.0;  // ms: when the first queued byte started on the line
    qint64 delivered = 0;
  };
  void receive(Direction direction, const QByteArray& bytes);
  void onTick();
  void enqueue(Lane& lane, const QByteArray& bytes);
  void drain(Lane& lane);
  Millis now() const { return m_clock.elapsed(); }
  double nowPrecise() const { return m_clock.nsecsElapsed() / 1e6; }

  std::array<Lane, 2> m_lanes;
  int m_baud = 0;
  bool m_dead = false;
  QElapsedTimer m_clock;
  // A timerfd (Linux) wakes the relay when queued bytes are due: Qt's timers count whole
  // milliseconds, which would add up to a millisecond to every frame on a fast line.
  int m_alarmFd = -1;
  QSocketNotifier* m_alarm = nullptr;
  void armAlarm();
  QTimer* m_timer;
};

}  // namespace bd::test
