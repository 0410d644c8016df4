// SPDX-License-Identifier: MIT
// TcpTransport on 127.0.0.1: the client and the listener exchange bytes exactly; a refused
// connection is one clear line; the listener serves one client at a time; a client whose peer
// closes goes Lost and comes back by itself.
#include "transport/tcp_transport.h"

#include <gtest/gtest.h>

#include <QSignalSpy>

#include "tests/support/free_port.h"
#include "tests/support/transport/transport_test_support.h"

namespace bd {
namespace {

using test::ByteSink;
using test::freeTcpPort;
using test::seededBytes;
using test::waitFor;

const QString kLocal = QStringLiteral("127.0.0.1");

// Runs the event loop for `ms` (to see that something does NOT happen).
void settle(int ms) {
  waitFor([] { return false; }, ms);
}

// Writes `bytes` in pieces of 1 to 4000 bytes, as a link writes frames.
void writeInPieces(TcpTransport& transport, const QByteArray& bytes) {
  qsizetype at = 0;
  for (qsizetype piece = 1; at < bytes.size(); piece = piece * 7 % 4001) {
    const qsizetype n = std::min(piece, bytes.size() - at);
    ASSERT_TRUE(transport.write(bytes.mid(at, n)));
    at += n;
  }
}

TEST(TcpTransport, ClientAndListenerExchangeA100kBBurstBothWaysExactAndInOrder) {
  TcpTransport listener(TcpTransport::Role::Listen, kLocal, 0);
  ASSERT_TRUE(listener.open());
  ASSERT_NE(listener.localPort(), 0);
  EXPECT_EQ(listener.description(),
            QStringLiteral("tcp listen 127.0.0.1:%1").arg(listener.localPort()));
  TcpTransport client(TcpTransport::Role::Client, kLocal, listener.localPort());
  EXPECT_EQ(client.description(), QStringLiteral("tcp 127.0.0.1:%1").arg(listener.localPort()));
  ByteSink atListener(listener);
  ByteSink atClient(client);
  QSignalSpy accepted(&listener, &TcpTransport::clientConnected);
  ASSERT_TRUE(client.open());
  EXPECT_EQ(client.state(), Transport::State::Open);
  ASSERT_TRUE(waitFor([&] { return listener.hasClient(); }));
  ASSERT_EQ(accepted.count(), 1);
  EXPECT_EQ(accepted.at(0).at(0).toString(),
            QStringLiteral("127.0.0.1:%1").arg(client.localPort()));

  const QByteArray up = seededBytes(100'000, 1);
  const QByteArray down = seededBytes(100'000, 2);
  writeInPieces(client, up);
  writeInPieces(listener, down);
  ASSERT_TRUE(waitFor([&] {
    return atListener.bytes().size() >= up.size() && atClient.bytes().size() >= down.size();
  }));
  EXPECT_TRUE(atListener.bytes() == up);  // not EXPECT_EQ: 100 kB would fill the log
  EXPECT_TRUE(atClient.bytes() == down);
  EXPECT_EQ(client.bytesOut(), up.size());
  EXPECT_EQ(listener.bytesIn(), up.size());
  EXPECT_EQ(listener.bytesOut(), down.size());
  EXPECT_EQ(client.bytesIn(), down.size());
}

TEST(TcpTransport, ARefusedConnectionIsOneClearLineAndStaysClosed) {
  const quint16 port = freeTcpPort();  // nobody listens there
  TcpTransport client(TcpTransport::Role::Client, kLocal, port);
  QSignalSpy errors(&client, &Transport::errorOccurred);
  QSignalSpy states(&client, &Transport::stateChanged);
  EXPECT_FALSE(client.open());
  EXPECT_EQ(client.state(), Transport::State::Closed);
  ASSERT_EQ(errors.count(), 1);
  EXPECT_EQ(errors.at(0).at(0).toString(),
            QStringLiteral("tcp 127.0.0.1:%1: connection refused").arg(port));
  EXPECT_FALSE(client.canWrite());
  settle(700);  // longer than the reconnect interval: an open that failed does not retry
  EXPECT_EQ(errors.count(), 1);
  EXPECT_EQ(states.count(), 0);
}

TEST(TcpTransport, AnUnresolvableHostIsOneLine) {
  TcpTransport client(TcpTransport::Role::Client, QStringLiteral("no-such-host.invalid"), 5760);
  QSignalSpy errors(&client, &Transport::errorOccurred);
  EXPECT_FALSE(client.open());
  ASSERT_EQ(errors.count(), 1);
  EXPECT_EQ(errors.at(0).at(0).toString(),
            QStringLiteral("tcp no-such-host.invalid:5760: cannot resolve host "
                           "'no-such-host.invalid'"));
}

TEST(TcpTransport, ListeningOnATakenPortFails) {
  TcpTransport first(TcpTransport::Role::Listen, kLocal, 0);
  ASSERT_TRUE(first.open());
  TcpTransport second(TcpTransport::Role::Listen, kLocal, first.localPort());
  QSignalSpy errors(&second, &Transport::errorOccurred);
  EXPECT_FALSE(second.open());
  EXPECT_EQ(second.state(), Transport::State::Closed);
  EXPECT_EQ(errors.count(), 1);
}

TEST(TcpTransport, AListenerWithoutAClientCannotWrite) {
  TcpTransport listener(TcpTransport::Role::Listen, kLocal, 0);
  ASSERT_TRUE(listener.open());
  EXPECT_EQ(listener.state(), Transport::State::Open);
  EXPECT_FALSE(listener.canWrite());
  QSignalSpy errors(&listener, &Transport::errorOccurred);
  EXPECT_FALSE(listener.write("x"));
  EXPECT_EQ(errors.count(), 1);
  EXPECT_EQ(listener.bytesOut(), 0);
}

TEST(TcpTransport, TheListenerServesOneClientAtATime) {
  TcpTransport listener(TcpTransport::Role::Listen, kLocal, 0);
  ASSERT_TRUE(listener.open());
  QSignalSpy listenerErrors(&listener, &Transport::errorOccurred);
  ByteSink atListener(listener);
  TcpTransport first(TcpTransport::Role::Client, kLocal, listener.localPort());
  ASSERT_TRUE(first.open());
  ASSERT_TRUE(waitFor([&] { return listener.hasClient(); }));

  // The second is let in by the kernel, then closed at once: Lost, and retrying every 500 ms.
  TcpTransport second(TcpTransport::Role::Client, kLocal, listener.localPort());
  QSignalSpy secondErrors(&second, &Transport::errorOccurred);
  ASSERT_TRUE(second.open());
  ASSERT_TRUE(waitFor([&] { return second.state() == Transport::State::Lost; }));
  ASSERT_EQ(listenerErrors.count(), 1);
  EXPECT_TRUE(listenerErrors.at(0).at(0).toString().contains(
      QStringLiteral("refused a second client 127.0.0.1:")))
      << listenerErrors.at(0).at(0).toString().toStdString();
  EXPECT_TRUE(listenerErrors.at(0).at(0).toString().contains(
      QStringLiteral("serving 127.0.0.1:%1").arg(first.localPort())));
  EXPECT_EQ(secondErrors.count(), 1);  // its loss; the refused retries say nothing
  ASSERT_TRUE(waitFor([&] { return listener.refusedClients() >= 2; }));  // a retry, refused too
  EXPECT_EQ(listenerErrors.count(), 1);  // the same host is reported once
  EXPECT_EQ(secondErrors.count(), 1);

  // The first is still the one served.
  ASSERT_TRUE(first.write("first"));
  ASSERT_TRUE(waitFor([&] { return atListener.bytes() == "first"; }));
  ASSERT_TRUE(listener.write("to first"));
  ByteSink atFirst(first);
  ASSERT_TRUE(waitFor([&] { return atFirst.bytes() == "to first"; }));

  // When the first leaves, the second's next retry is accepted.
  QSignalSpy gone(&listener, &TcpTransport::clientDisconnected);
  first.close();
  ASSERT_TRUE(waitFor([&] { return gone.count() == 1; }));
  ASSERT_TRUE(
      waitFor([&] { return listener.hasClient() && second.state() == Transport::State::Open; }));
  ASSERT_TRUE(second.write("second"));
  ASSERT_TRUE(waitFor([&] { return atListener.bytes() == "firstsecond"; }));
  ByteSink atSecond(second);
  ASSERT_TRUE(listener.write("to second"));
  ASSERT_TRUE(waitFor([&] { return atSecond.bytes() == "to second"; }));
}

TEST(TcpTransport, AClientGoesLostWhenThePeerClosesAndBackToOpenWhenItListensAgain) {
  TcpTransport listener(TcpTransport::Role::Listen, kLocal, 0);
  ASSERT_TRUE(listener.open());
  const quint16 port = listener.localPort();
  TcpTransport client(TcpTransport::Role::Client, kLocal, port);
  ASSERT_TRUE(client.open());
  ASSERT_TRUE(waitFor([&] { return listener.hasClient(); }));
  QSignalSpy errors(&client, &Transport::errorOccurred);
  QSignalSpy states(&client, &Transport::stateChanged);

  listener.close();  // the simulator stops: its client socket closes
  ASSERT_TRUE(waitFor([&] { return client.state() == Transport::State::Lost; }));
  ASSERT_EQ(errors.count(), 1);
  EXPECT_EQ(errors.at(0).at(0).toString(),
            QStringLiteral("tcp 127.0.0.1:%1: connection lost (the peer closed the connection)")
                .arg(port));
  EXPECT_FALSE(client.canWrite());
  settle(1200);  // two refused retries, silent
  EXPECT_EQ(client.state(), Transport::State::Lost);
  EXPECT_EQ(errors.count(), 1);

  TcpTransport restarted(TcpTransport::Role::Listen, kLocal, port);  // the simulator is back
  ASSERT_TRUE(restarted.open());
  ASSERT_TRUE(waitFor([&] { return client.state() == Transport::State::Open; }));
  ASSERT_TRUE(waitFor([&] { return restarted.hasClient(); }));
  ASSERT_EQ(states.count(), 2);  // Lost, Open
  EXPECT_EQ(states.at(1).at(0).value<Transport::State>(), Transport::State::Open);
  ByteSink atRestarted(restarted);
  ASSERT_TRUE(client.write("again"));
  ASSERT_TRUE(waitFor([&] { return atRestarted.bytes() == "again"; }));
}

TEST(TcpTransport, CloseStopsTheRetries) {
  const quint16 port = freeTcpPort();
  TcpTransport listener(TcpTransport::Role::Listen, kLocal, port);
  ASSERT_TRUE(listener.open());
  TcpTransport client(TcpTransport::Role::Client, kLocal, port);
  ASSERT_TRUE(client.open());
  listener.close();
  ASSERT_TRUE(waitFor([&] { return client.state() == Transport::State::Lost; }));
  client.close();
  EXPECT_EQ(client.state(), Transport::State::Closed);
  ASSERT_TRUE(listener.open());
  settle(1200);
  EXPECT_FALSE(listener.hasClient());
  EXPECT_EQ(client.state(), Transport::State::Closed);
}

}  // namespace
}  // namespace bd
