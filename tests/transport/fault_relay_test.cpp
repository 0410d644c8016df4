// SPDX-License-Identifier: MIT
// The test relay itself: two serial ports joined through their pseudo-terminal masters carry bytes
// both ways, never faster than the paced line rate, with seeded faults, or not at all when dead.
#include "tests/support/transport/fault_relay.h"

#include <gtest/gtest.h>

#include <QElapsedTimer>
#include <QSignalSpy>

#include "tests/support/transport/transport_test_support.h"
#include "transport/pty_master_transport.h"
#include "transport/serial_transport.h"

namespace bd::test {
namespace {

// Two serial ports, each on its own pseudo-terminal, the masters joined by a relay: one cable.
struct RelayedCable {
  PtyMasterTransport masterA, masterB;
  std::optional<SerialTransport> portA, portB;
  std::optional<FaultRelay> relay;

  explicit RelayedCable(int baud = 115200) {
    EXPECT_TRUE(masterA.open());
    EXPECT_TRUE(masterB.open());
    portA.emplace(masterA.slavePath(), baud);
    portB.emplace(masterB.slavePath(), baud);
    EXPECT_TRUE(portA->open());
    EXPECT_TRUE(portB->open());
    relay.emplace(masterA, masterB);
  }
};

TEST(FaultRelay, JoinsTwoSerialPortsBothWays) {
  RelayedCable cable;
  ByteSink atA(*cable.portA), atB(*cable.portB);
  const QByteArray aToB = seededBytes(20000, 1), bToA = seededBytes(7000, 2);
  ASSERT_TRUE(cable.portA->write(aToB));
  ASSERT_TRUE(cable.portB->write(bToA));
  EXPECT_TRUE(waitFor([&] { return atB.bytes().size() >= aToB.size(); }));
  EXPECT_TRUE(waitFor([&] { return atA.bytes().size() >= bToA.size(); }));
  EXPECT_EQ(atB.bytes(), aToB);
  EXPECT_EQ(atA.bytes(), bToA);
  EXPECT_EQ(cable.relay->delivered(FaultRelay::AToB), aToB.size());
  EXPECT_EQ(cable.relay->delivered(FaultRelay::BToA), bToA.size());
}

// The one timing assertion here is a lower bound that holds by construction (the relay never
// releases more than the line carries); how close to the bound it gets is measured, not asserted.
TEST(FaultRelay, PacedLineIsNeverFasterThanItsBaudRate) {
  constexpr int kBaud = 38400;
  RelayedCable cable(kBaud);
  cable.relay->setBaud(kBaud);
  ByteSink atB(*cable.portB);
  QSignalSpy chunks(cable.portB.operator->(), &Transport::bytesReceived);
  const QByteArray bytes = seededBytes(1920, 3);  // 0.5 s on the line
  QElapsedTimer clock;
  clock.start();
  ASSERT_TRUE(cable.portA->write(bytes));
  ASSERT_TRUE(waitFor([&] { return atB.bytes().size() >= bytes.size(); }));
  const double lineMs = bytes.size() * 10.0 * 1000.0 / kBaud;
  EXPECT_GE(clock.elapsed(), lineMs * 0.95);
  EXPECT_GT(chunks.count(), 10);  // delivered as a stream, not in one piece
  EXPECT_EQ(atB.bytes(), bytes);
  RecordProperty("line_ms", static_cast<int>(lineMs));
  RecordProperty("measured_ms", static_cast<int>(clock.elapsed()));
}

QByteArray relayOnceWithFaults(const QByteArray& bytes, std::uint64_t seed,
                               FaultInjector::Counts* counts) {
  RelayedCable cable;
  FaultRates rates;
  rates.corruptByte = 0.01;
  rates.dropByte = 0.01;
  cable.relay->setFaults(FaultRelay::AToB, rates, seed);
  ByteSink atB(*cable.portB);
  EXPECT_TRUE(cable.portA->write(bytes));
  // Done when every byte the relay delivered has come out of B's port.
  EXPECT_TRUE(waitFor([&] {
    const qint64 delivered = cable.relay->delivered(FaultRelay::AToB);
    const auto* c = cable.relay->faultCounts(FaultRelay::AToB);
    return delivered > 0 && cable.relay->idle() &&
           delivered + static_cast<qint64>(c->bytesDropped) >= bytes.size() &&
           atB.bytes().size() >= delivered;
  }));
  *counts = *cable.relay->faultCounts(FaultRelay::AToB);
  return atB.bytes();
}

TEST(FaultRelay, InjectsSeededFaultsReproducibly) {
  const QByteArray bytes = seededBytes(10000, 4);
  FaultInjector::Counts first{}, second{}, other{};
  const QByteArray once = relayOnceWithFaults(bytes, 42, &first);
  const QByteArray again = relayOnceWithFaults(bytes, 42, &second);
  const QByteArray otherSeed = relayOnceWithFaults(bytes, 43, &other);
  EXPECT_NE(once, bytes);
  EXPECT_GT(first.bytesCorrupted, 0u);
  EXPECT_GT(first.bytesDropped, 0u);
  EXPECT_EQ(once.size(), bytes.size() - static_cast<qsizetype>(first.bytesDropped));
  EXPECT_EQ(once, again);
  EXPECT_NE(once, otherSeed);
}

TEST(FaultRelay, DeadLinkCarriesNothingUntilRevived) {
  RelayedCable cable;
  cable.relay->setDead(true);
  ByteSink atB(*cable.portB);
  QSignalSpy arrivals(cable.portB.operator->(), &Transport::bytesReceived);
  ASSERT_TRUE(cable.portA->write("lost"));
  EXPECT_FALSE(arrivals.wait(300));
  cable.relay->setDead(false);
  ASSERT_TRUE(cable.portA->write("found"));
  EXPECT_TRUE(waitFor([&] { return atB.bytes() == "found"; }));
}

}  // namespace
}  // namespace bd::test
