// SPDX-License-Identifier: MIT
// UdpTransport on 127.0.0.1 with ephemeral ports: the listener is bound to the first sender (or
// to the peer its caller names) and drops everyone else's datagrams; the sender sends to its
// host:port.
#include "transport/udp_transport.h"

#include <gtest/gtest.h>

#include <QSignalSpy>
#include <optional>

#include "tests/support/transport/transport_test_support.h"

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

// Runs the event loop for `ms` (to see that something does NOT happen).
void settle(int ms) {
  waitFor([] { return false; }, ms);
}

struct TwoSenders {
  UdpTransport listener{UdpTransport::Role::Listen, QStringLiteral("127.0.0.1"), 0};
  std::optional<UdpTransport> first, second;
  TwoSenders() {
    EXPECT_TRUE(listener.open());
    first.emplace(UdpTransport::Role::Send, QStringLiteral("127.0.0.1"), listener.localPort());
    second.emplace(UdpTransport::Role::Send, QStringLiteral("127.0.0.1"), listener.localPort());
    EXPECT_TRUE(first->open());
    EXPECT_TRUE(second->open());
  }
  QString endpoint(const UdpTransport& sender) const {
    return QStringLiteral("127.0.0.1:%1").arg(sender.localPort());
  }
};

TEST(UdpTransport, ListenerIsBoundToTheFirstSenderAndIgnoresAnyOther) {
  TwoSenders net;
  ByteSink atListener(net.listener);
  ByteSink atFirst(*net.first);
  ByteSink atSecond(*net.second);
  QSignalSpy ignored(&net.listener, &UdpTransport::senderIgnored);
  ASSERT_TRUE(net.first->write("a"));
  ASSERT_TRUE(waitFor([&] { return atListener.bytes() == "a"; }));
  EXPECT_EQ(net.listener.peerPort(), net.first->localPort());
  for (int i = 0; i < 3; ++i)
    ASSERT_TRUE(net.second->write("b"));
  ASSERT_TRUE(waitFor([&] { return net.listener.ignoredDatagrams() == 3; }));
  ASSERT_TRUE(net.first->write("c"));
  ASSERT_TRUE(waitFor([&] { return atListener.bytes() == "ac"; }));
  EXPECT_EQ(net.listener.bytesIn(), 2);  // the ignored ones are not the link's bytes
  ASSERT_EQ(ignored.count(), 1);         // once per foreign sender
  EXPECT_EQ(ignored.at(0).at(0).toString(),
            QStringLiteral("udp listen 127.0.0.1:%1: ignoring datagrams from %2 (bound to %3)")
                .arg(net.listener.localPort())
                .arg(net.endpoint(*net.second), net.endpoint(*net.first)));

  ASSERT_TRUE(net.listener.write("reply"));
  ASSERT_TRUE(waitFor([&] { return atFirst.bytes() == "reply"; }));
  settle(100);
  EXPECT_TRUE(atSecond.bytes().isEmpty());
}

TEST(UdpTransport, UnbindingOrClosingLetsTheNextSenderBind) {
  TwoSenders net;
  ByteSink atListener(net.listener);
  ByteSink atSecond(*net.second);
  ASSERT_TRUE(net.first->write("a"));
  ASSERT_TRUE(waitFor([&] { return net.listener.hasPeer(); }));
  net.listener.unbindPeer();
  EXPECT_FALSE(net.listener.hasPeer());
  EXPECT_FALSE(net.listener.canWrite());
  ASSERT_TRUE(net.second->write("b"));
  ASSERT_TRUE(waitFor([&] { return atListener.bytes() == "ab"; }));
  EXPECT_EQ(net.listener.peerPort(), net.second->localPort());
  ASSERT_TRUE(net.listener.write("to second"));
  ASSERT_TRUE(waitFor([&] { return atSecond.bytes() == "to second"; }));

  const quint16 port = net.listener.localPort();
  net.listener.close();
  EXPECT_FALSE(net.listener.hasPeer());
  UdpTransport reopened(UdpTransport::Role::Listen, QStringLiteral("127.0.0.1"), port);
  ASSERT_TRUE(reopened.open());
  EXPECT_FALSE(reopened.hasPeer());
}

// The mode a later change needs (bind on the vehicle's first valid HEARTBEAT): the caller decides.
TEST(UdpTransport, ManualBindingHearsEveryoneUntilTheCallerBinds) {
  TwoSenders net;
  net.listener.setPeerBinding(UdpTransport::PeerBinding::Manual);
  QStringList senders;
  QObject::connect(&net.listener, &Transport::bytesReceived, [&](const QByteArray& bytes) {
    senders << QStringLiteral("%1 from %2")
                   .arg(QString::fromLatin1(bytes))
                   .arg(net.listener.lastSenderPort());
  });
  ASSERT_TRUE(net.first->write("a"));
  ASSERT_TRUE(waitFor([&] { return senders.size() == 1; }));
  ASSERT_TRUE(net.second->write("b"));
  ASSERT_TRUE(waitFor([&] { return senders.size() == 2; }));
  EXPECT_EQ(senders, (QStringList{QStringLiteral("a from %1").arg(net.first->localPort()),
                                  QStringLiteral("b from %1").arg(net.second->localPort())}));
  EXPECT_FALSE(net.listener.hasPeer());
  EXPECT_FALSE(net.listener.canWrite());

  net.listener.bindPeer(QHostAddress::LocalHost, net.second->localPort());
  ASSERT_TRUE(net.first->write("c"));
  ASSERT_TRUE(waitFor([&] { return net.listener.ignoredDatagrams() == 1; }));
  ASSERT_TRUE(net.second->write("d"));
  ASSERT_TRUE(waitFor([&] { return senders.size() == 3; }));
  EXPECT_TRUE(senders.last().startsWith(QStringLiteral("d ")));
  ByteSink atSecond(*net.second);
  ASSERT_TRUE(net.listener.write("hi"));
  ASSERT_TRUE(waitFor([&] { return atSecond.bytes() == "hi"; }));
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
