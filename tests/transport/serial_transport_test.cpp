// SPDX-License-Identifier: MIT
// SerialTransport over pseudo-terminal pairs: bytes both ways at two baud rates, and a device that
// vanishes (the cable pulled) is reported as Lost and reopened when it comes back.
#include "transport/serial_transport.h"

#include <gtest/gtest.h>
#include <termios.h>

#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>

#include "tests/support/transport/transport_test_support.h"
#include "transport/pty_master_transport.h"

namespace bd {
namespace {

using test::ByteSink;
using test::seededBytes;
using test::waitFor;

speed_t lineSpeed(const PtyPair& pty) {
  termios attributes{};
  tcgetattr(pty.masterFd(), &attributes);
  return cfgetospeed(&attributes);
}

void expectBytesBothWays(PtyMasterTransport& cable, SerialTransport& port, std::uint64_t seed) {
  ByteSink atPort(port);
  ByteSink atCable(cable);
  const QByteArray toPort = seededBytes(5000, seed);
  const QByteArray toCable = seededBytes(3000, seed + 1);
  ASSERT_TRUE(cable.write(toPort));
  ASSERT_TRUE(port.write(toCable));
  EXPECT_TRUE(waitFor([&] { return atPort.bytes().size() >= toPort.size(); }));
  EXPECT_TRUE(waitFor([&] { return atCable.bytes().size() >= toCable.size(); }));
  EXPECT_EQ(atPort.bytes(), toPort);
  EXPECT_EQ(atCable.bytes(), toCable);
}

class SerialAtBaud : public ::testing::TestWithParam<std::pair<int, speed_t>> {};

TEST_P(SerialAtBaud, CarriesBytesBothWaysAtTheChosenBaudRate) {
  const auto [baud, speed] = GetParam();
  PtyMasterTransport cable;
  ASSERT_TRUE(cable.open()) << cable.slavePath().toStdString();
  SerialTransport port(cable.slavePath(), baud);
  ASSERT_TRUE(port.open());
  EXPECT_EQ(port.state(), Transport::State::Open);
  EXPECT_EQ(lineSpeed(cable.pty()), speed);  // the line's termios as the port set them
  expectBytesBothWays(cable, port, static_cast<std::uint64_t>(baud));
  EXPECT_EQ(port.bytesIn(), 5000);
  EXPECT_EQ(port.bytesOut(), 3000);
}

INSTANTIATE_TEST_SUITE_P(Bauds, SerialAtBaud,
                         ::testing::Values(std::pair<int, speed_t>{115200, B115200},
                                           std::pair<int, speed_t>{57600, B57600}));

TEST(SerialTransport, OpeningAMissingDeviceFailsWithItsName) {
  QTemporaryDir dir;
  const QString missing = dir.filePath(QStringLiteral("ttyNothing"));
  SerialTransport port(missing);
  QSignalSpy errors(&port, &Transport::errorOccurred);
  EXPECT_FALSE(port.open());
  EXPECT_EQ(port.state(), Transport::State::Closed);
  ASSERT_EQ(errors.count(), 1);
  EXPECT_TRUE(errors.at(0).at(0).toString().contains(missing));
}

TEST(SerialTransport, AVanishedDeviceIsReportedAndReopenedWhenItComesBack) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString device = dir.filePath(QStringLiteral("ttyROBOT"));  // a stable name, like udev's
  PtyMasterTransport cable;
  ASSERT_TRUE(cable.open());
  ASSERT_TRUE(QFile::link(cable.slavePath(), device));
  SerialTransport port(device);
  QSignalSpy states(&port, &Transport::stateChanged);
  QSignalSpy errors(&port, &Transport::errorOccurred);
  ASSERT_TRUE(port.open());
  expectBytesBothWays(cable, port, 7);

  // Pull the cable: the far end closes and the device node goes away.
  cable.close();
  ASSERT_TRUE(QFile::remove(device));
  EXPECT_TRUE(waitFor([&] { return port.state() == Transport::State::Lost; }));
  ASSERT_GE(errors.count(), 1);
  EXPECT_TRUE(errors.last().at(0).toString().contains(QStringLiteral("device lost")));

  // Plug it back: a new pseudo-terminal under the same name; the port reopens by itself.
  ASSERT_TRUE(cable.open());
  ASSERT_TRUE(QFile::link(cable.slavePath(), device));
  EXPECT_TRUE(waitFor([&] { return port.state() == Transport::State::Open; }));
  expectBytesBothWays(cable, port, 8);

  ASSERT_EQ(states.count(), 3);  // Open, Lost, Open
  EXPECT_EQ(states.at(1).at(0).value<Transport::State>(), Transport::State::Lost);
  EXPECT_EQ(states.at(2).at(0).value<Transport::State>(), Transport::State::Open);
}

TEST(SerialTransport, CloseWhileLostStopsLookingForTheDevice) {
  QTemporaryDir dir;
  const QString device = dir.filePath(QStringLiteral("ttyROBOT"));
  PtyMasterTransport cable;
  ASSERT_TRUE(cable.open());
  ASSERT_TRUE(QFile::link(cable.slavePath(), device));
  SerialTransport port(device);
  port.setReconnectInterval(20);
  ASSERT_TRUE(port.open());
  cable.close();
  ASSERT_TRUE(QFile::remove(device));
  ASSERT_TRUE(waitFor([&] { return port.state() == Transport::State::Lost; }));
  port.close();
  ASSERT_TRUE(cable.open());
  ASSERT_TRUE(QFile::link(cable.slavePath(), device));
  // Several reconnect intervals pass with the device present; the closed port stays closed.
  QSignalSpy states(&port, &Transport::stateChanged);
  EXPECT_FALSE(states.wait(300));
  EXPECT_EQ(port.state(), Transport::State::Closed);
}

}  // namespace
}  // namespace bd
