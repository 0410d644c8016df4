// SPDX-License-Identifier: MIT
// FaultRelay: faults first (as the bytes arrive), then a per-direction queue that a 1 ms timer
// drains at the line rate.
#include "tests/transport/fault_relay.h"

#include <algorithm>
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
}

void FaultRelay::setFaults(Direction direction, const FaultRates& rates, std::uint64_t seed) {
  m_lanes[direction].faults.emplace(rates, seed);
}

void FaultRelay::setBaud(int baud) { m_baud = baud; }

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
    lane.queue += bytes;
  } else {
    const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.constData());
    lane.queue += toBytes(lane.faults->process(std::span(data, bytes.size()), now()));
  }
  if (m_baud == 0)
    drain(lane, static_cast<double>(lane.queue.size()));
}

void FaultRelay::onTick() {
  const qint64 t = now();
  const double lineBytes = m_baud == 0 ? 0.0 : (t - m_lastTick) * (m_baud / 10.0) / 1000.0;
  m_lastTick = t;
  for (Lane& lane : m_lanes) {
    if (lane.faults && !m_dead)
      lane.queue += toBytes(lane.faults->release(t));
    drain(lane, m_baud == 0 ? static_cast<double>(lane.queue.size()) : lineBytes);
  }
}

void FaultRelay::drain(Lane& lane, double lineBytes) {
  if (lane.queue.isEmpty()) {
    lane.credit = 0;  // an idle line saves no time for later
    return;
  }
  lane.credit += lineBytes;
  const qsizetype n = std::min<qsizetype>(lane.queue.size(), static_cast<qsizetype>(lane.credit));
  if (n == 0)
    return;
  lane.credit -= static_cast<double>(n);
  lane.to->write(lane.queue.left(n));
  lane.queue.remove(0, n);
  lane.delivered += n;
}

}  // namespace bd::test
