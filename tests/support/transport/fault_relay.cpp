// SPDX-License-Identifier: MIT
// FaultRelay: faults first (as the bytes arrive), then a per-direction queue that a 1 ms timer
// drains at the line rate.
#include "tests/support/transport/fault_relay.h"

#include <sys/timerfd.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <span>

namespace bd::test {
namespace {

QByteArray toBytes(const std::vector<std::uint8_t>& v) {
  return QByteArray(reinterpret_cast<const char*>(v.data()), static_cast<qsizetype>(v.size()));
}

}  // namespace

FaultRelay::FaultRelay(Transport& a, Transport& b, QObject* parent)
    : QObject(parent), m_timer(new QTimer(this)) {
  m_lanes[AToB].to = &b;
  m_lanes[BToA].to = &a;
  connect(&a, &Transport::bytesReceived, this,
          [this](const QByteArray& bytes) { receive(AToB, bytes); });
  connect(&b, &Transport::bytesReceived, this,
          [this](const QByteArray& bytes) { receive(BToA, bytes); });
  m_clock.start();
  m_timer->setTimerType(Qt::PreciseTimer);
  m_timer->setInterval(1);
  connect(m_timer, &QTimer::timeout, this, &FaultRelay::onTick);
  m_timer->start();
  m_alarmFd = timerfd_create(CLOCK_MONOTONIC, TFD_NONBLOCK | TFD_CLOEXEC);
  if (m_alarmFd >= 0) {
    m_alarm = new QSocketNotifier(m_alarmFd, QSocketNotifier::Read, this);
    connect(m_alarm, &QSocketNotifier::activated, this, [this] {
      std::uint64_t expirations = 0;
      [[maybe_unused]] const ssize_t r = ::read(m_alarmFd, &expirations, sizeof expirations);
      onTick();
    });
  }
}

FaultRelay::~FaultRelay() {
  delete m_alarm;
  if (m_alarmFd >= 0)
    ::close(m_alarmFd);
}

// Wakes at the earliest moment a lane has a byte due, but at most 1 ms ahead (bytes flow in
// chunks of at most a millisecond of line time, as from a UART's driver).
void FaultRelay::armAlarm() {
  if (m_alarmFd < 0 || m_baud == 0)
    return;
  const double byteMs = 10.0 * 1000.0 / m_baud;
  double wake = -1;
  for (const Lane& lane : m_lanes) {
    if (lane.queue.isEmpty())
      continue;
    const double allDone = lane.lineStart + lane.queue.size() * byteMs;
    const double due = std::min(allDone, std::max(lane.lineStart + byteMs, nowPrecise() + 1.0));
    wake = wake < 0 ? due : std::min(wake, due);
  }
  if (wake < 0)
    return;
  const double delayMs = std::max(0.001, wake - nowPrecise());
  itimerspec spec{};
  spec.it_value.tv_sec = static_cast<time_t>(delayMs / 1000.0);
  spec.it_value.tv_nsec = static_cast<long>(std::fmod(delayMs, 1000.0) * 1e6) + 1000;  // +1 us
  timerfd_settime(m_alarmFd, 0, &spec, nullptr);
}

void FaultRelay::setFaults(Direction direction, const FaultRates& rates, std::uint64_t seed) {
  m_lanes[direction].faults.emplace(rates, seed);
}

void FaultRelay::setBaud(int baud) {
  m_baud = baud;
}

void FaultRelay::setDead(bool dead) {
  m_dead = dead;
  if (dead) {
    for (Lane& lane : m_lanes)
      lane.queue.clear();
  }
}

const FaultInjector::Counts* FaultRelay::faultCounts(Direction direction) const {
  const Lane& lane = m_lanes[direction];
  return lane.faults ? &lane.faults->counts() : nullptr;
}

bool FaultRelay::idle() const {
  return std::all_of(m_lanes.begin(), m_lanes.end(),
                     [](const Lane& lane) { return lane.queue.isEmpty(); });
}

void FaultRelay::receive(Direction direction, const QByteArray& bytes) {
  if (m_dead)
    return;
  Lane& lane = m_lanes[direction];
  if (!lane.faults) {
    enqueue(lane, bytes);
  } else {
    const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.constData());
    enqueue(lane, toBytes(lane.faults->process(std::span(data, bytes.size()), now())));
  }
  drain(lane);
  armAlarm();
}

void FaultRelay::enqueue(Lane& lane, const QByteArray& bytes) {
  if (bytes.isEmpty())
    return;
  // An idle line starts sending at once; a busy one when its queue gets there.
  if (lane.queue.isEmpty())
    lane.lineStart = std::max(lane.lineStart, nowPrecise());
  lane.queue += bytes;
}

void FaultRelay::onTick() {
  for (Lane& lane : m_lanes) {
    if (lane.faults && !m_dead)
      enqueue(lane, toBytes(lane.faults->release(now())));
    drain(lane);
  }
  armAlarm();
}

// Delivers the bytes whose last bit has left the line by now (8N1: 10 bit times per byte).
void FaultRelay::drain(Lane& lane) {
  if (lane.queue.isEmpty())
    return;
  qsizetype n = lane.queue.size();
  if (m_baud > 0) {
    const double byteMs = 10.0 * 1000.0 / m_baud;
    const double sent = (nowPrecise() - lane.lineStart) / byteMs;
    n = std::min<qsizetype>(n, static_cast<qsizetype>(std::max(0.0, sent)));
    if (n == 0)
      return;
    lane.lineStart += static_cast<double>(n) * byteMs;
  }
  lane.to->write(lane.queue.left(n));
  lane.queue.remove(0, n);
  lane.delivered += n;
}

}  // namespace bd::test
