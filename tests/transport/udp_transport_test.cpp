// SPDX-License-Identifier: MIT
// UdpTransport on 127.0.0.1 with ephemeral ports: the listener replies to whoever spoke last, the
// sender sends to its host:port.
#include "transport/udp_transport.h"

#include <gtest/gtest.h>

#include <QSignalSpy>

#include "tests/transport/transport_test_support.h"

namespace bd {
namespace {

using test::ByteSink;
using test::seededBytes;
using test::waitFor;

TEST(UdpTransport, ListenerAndSenderExchangeBytesBothWays) {
  UdpTransport listener(UdpTransport::Role::Listen, QStringLiteral("127.0.0.1"), 0);
  ASSERT_TRUE(listener.open());
  ASSERT_NE(listener.localPort(), 0);
  UdpTransport sender(UdpTransport::Role::Send, QStringLiteral("127.0.0.1"), listener.localPort());
  ASSERT_TRUE(sender.open());
  ByteSink atListener(listener);
  ByteSink atSender(sender);

  const QByteArray ping = seededBytes(280, 1);  // one MAVLink frame's worth
  ASSERT_TRUE(sender.write(ping));
  ASSERT_TRUE(waitFor([&] { return atListener.bytes().size() >= ping.size(); }));
  EXPECT_EQ(atListener.bytes(), ping);

  const QByteArray pong = seededBytes(100, 2);
  ASSERT_TRUE(listener.write(pong));
  ASSERT_TRUE(waitFor([&] { return atSender.bytes().size() >= pong.size(); }));
  EXPECT_EQ(atSender.bytes(), pong);
  EXPECT_EQ(listener.bytesIn(), ping.size());
  EXPECT_EQ(listener.bytesOut(), pong.size());
}

TEST(UdpTransport, ListenerCannotWriteBeforeAPeerHasSpoken) {
  UdpTransport listener(UdpTransport::Role::Listen, QStringLiteral("127.0.0.1"), 0);
  ASSERT_TRUE(listener.open());
  QSignalSpy errors(&listener, &Transport::errorOccurred);
  EXPECT_FALSE(listener.hasPeer());
  EXPECT_FALSE(listener.write("x"));
  EXPECT_EQ(errors.count(), 1);
}

TEST(UdpTransport, ListenerRepliesToWhoeverSpokeLast) {
  UdpTransport listener(UdpTransport::Role::Listen, QStringLiteral("127.0.0.1"), 0);
  ASSERT_TRUE(listener.open());
  UdpTransport first(UdpTransport::Role::Send, QStringLiteral("127.0.0.1"), listener.localPort());
  UdpTransport second(UdpTransport::Role::Send, QStringLiteral("127.0.0.1"), listener.localPort());
  ASSERT_TRUE(first.open());
  ASSERT_TRUE(second.open());
  ByteSink atListener(listener);
  ByteSink atFirst(first);
  ByteSink atSecond(second);
  ASSERT_TRUE(first.write("a"));
  ASSERT_TRUE(waitFor([&] { return atListener.bytes() == "a"; }));
  ASSERT_TRUE(second.write("b"));
  ASSERT_TRUE(waitFor([&] { return atListener.bytes() == "ab"; }));
  ASSERT_TRUE(listener.write("reply"));
  ASSERT_TRUE(waitFor([&] { return atSecond.bytes() == "reply"; }));
  EXPECT_TRUE(atFirst.bytes().isEmpty());
}

TEST(UdpTransport, BindingATakenPortFails) {
  UdpTransport first(UdpTransport::Role::Listen, QStringLiteral("127.0.0.1"), 0);
  ASSERT_TRUE(first.open());
  UdpTransport second(UdpTransport::Role::Listen, QStringLiteral("127.0.0.1"), first.localPort());
  QSignalSpy errors(&second, &Transport::errorOccurred);
  EXPECT_FALSE(second.open());
  EXPECT_EQ(second.state(), Transport::State::Closed);
  EXPECT_EQ(errors.count(), 1);
}

}  // namespace
}  // namespace bd
