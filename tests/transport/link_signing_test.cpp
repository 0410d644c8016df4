// SPDX-License-Identifier: MIT
// The link locked to its owner (issue #23): the station and the simulator's vehicle share a key;
// an attacker on the same machine sends the vehicle a mission, MISSION_START and a disarm,
// unsigned and signed with another key, and nothing changes on the vehicle; a gimbal and other
// vehicles sending to the station's UDP port first do not take it, and the station binds to the
// real vehicle.
#include <gtest/gtest.h>

#include <QNetworkProxy>
#include <QSignalSpy>
#include <QUdpSocket>
#include <memory>
#include <optional>

#include "planner/link/frame_codec.h"
#include "planner/link/mission_control.h"
#include "planner/link/mission_items.h"
#include "planner/link/signing.h"
#include "tests/support/free_port.h"
#include "tests/support/message_helpers.h"
#include "tests/support/transport/transport_test_support.h"
#include "transport/link_session.h"
#include "transport/udp_transport.h"
#include "transport/vehicle_link.h"

namespace bd {
namespace {

using test::freeUdpPort;
using test::waitFor;

mav::SigningKey keyOf(std::uint8_t seed) {
  std::array<std::uint8_t, mav::SigningKey::kSize> bytes{};
  for (std::size_t i = 0; i < bytes.size(); ++i)
    bytes[i] = static_cast<std::uint8_t>(seed * 31 + i * 7 + 1);
  return mav::SigningKey(bytes);
}
const mav::SigningKey kOwnerKey = keyOf(1);
const mav::SigningKey kOtherKey = keyOf(2);

LinkConfig udpConfig(quint16 port) {
  LinkConfig c;
  c.kind = LinkConfig::Kind::Udp;
  c.port = port;
  return c;
}

// The simulator's generic vehicle sending to the station's UDP port, as `bulldozer-robot-sim
// --udp 127.0.0.1:PORT --signing-key K`.
std::unique_ptr<VehicleLink> udpVehicle(quint16 stationPort, const std::optional<mav::SigningKey>& key,
                                        std::uint8_t system = 1) {
  mav::VehicleOptions options;
  options.system = system;
  auto vehicle = std::make_unique<VehicleLink>(
      options, std::make_unique<UdpTransport>(UdpTransport::Role::Send, QStringLiteral("127.0.0.1"),
                                              stationPort));
  vehicle->setSigning(key);
  EXPECT_TRUE(vehicle->start());
  return vehicle;
}

quint16 localPortOf(VehicleLink& vehicle) {
  return static_cast<UdpTransport&>(vehicle.transport()).localPort();
}

// Another program on the same machine: a UDP socket of its own that sends frames as `system` /
// `component`, unsigned or signed with a key (its own signing clock and link id).
class Sender {
 public:
  Sender(std::uint8_t system, std::uint8_t component,
         const std::optional<mav::SigningKey>& key = std::nullopt, std::uint8_t linkId = 7)
      : m_encoder(system, component), m_clock(&mav::wallSigningTime) {
    m_socket.setProxy(QNetworkProxy::NoProxy);  // as UdpTransport: no libproxy lookup on bind
    EXPECT_TRUE(m_socket.bind(QHostAddress::LocalHost, 0));
    if (key)
      m_encoder.setSigning(*key, linkId, &m_clock);
  }
  void send(quint16 port, const mav::Message& message) {
    const std::vector<std::uint8_t> frame = m_encoder.encode(message);
    m_socket.writeDatagram(reinterpret_cast<const char*>(frame.data()),
                           static_cast<qint64>(frame.size()), QHostAddress::LocalHost, port);
  }
  quint16 port() const { return m_socket.localPort(); }

 private:
  QUdpSocket m_socket;
  mav::FrameEncoder m_encoder;
  mav::SigningClock m_clock;
};

std::vector<mav::MissionItemInt> missionOf(int n, double offset) {
  std::vector<Point2> path;
  for (int i = 0; i < n; ++i)
    path.push_back({offset + 0.5 * i, 1.0 + 0.25 * i});
  return mav::missionFromWorldPath(path, 1, 1);
}

mav::CommandLong command(std::uint16_t id, float param1 = 0, float param2 = 0) {
  return mav::testing::commandTo(id, param1, param2);
}

// A whole mission upload sent blind (the vehicle's requests go to the station), then MISSION_START.
void sendUploadAndStart(Sender& attacker, quint16 port, const std::vector<mav::MissionItemInt>& items) {
  mav::MissionCount count;
  count.targetSystem = 1;
  count.targetComponent = 1;
  count.count = static_cast<std::uint16_t>(items.size());
  attacker.send(port, count);
  for (const mav::MissionItemInt& item : items)
    attacker.send(port, item);
  attacker.send(port, command(mav::MAV_CMD_MISSION_START));
}

void settle(int ms = 400) {
  waitFor([] { return false; }, ms);
}

bool uploadAccepted(LinkSession& session, const std::vector<mav::MissionItemInt>& mission) {
  QSignalSpy finished(&session, &LinkSession::uploadFinished);
  session.sendMission(mission);
  return waitFor([&] { return finished.count() == 1; }) && finished.at(0).at(0).toBool();
}

TEST(LinkSigning, AnAttackerWithoutTheKeyChangesNothingOnTheVehicle) {
  const quint16 stationPort = freeUdpPort();
  LinkSession session;
  session.setSigning(kOwnerKey);
  session.connectLink(udpConfig(stationPort));
  const std::unique_ptr<VehicleLink> vehicle = udpVehicle(stationPort, kOwnerKey);
  ASSERT_TRUE(waitFor([&] { return session.state() == LinkState::Online; }));
  const auto ownerMission = missionOf(5, 0.0);
  ASSERT_TRUE(uploadAccepted(session, ownerMission));
  const quint16 vehiclePort = localPortOf(*vehicle);

  // Idle, holding the owner's mission: a new mission and MISSION_START, as the station (255/190).
  Sender unsignedAttacker(255, 190);
  Sender otherKeyAttacker(255, 190, kOtherKey);
  const auto attackMission = missionOf(3, 5.0);
  sendUploadAndStart(unsignedAttacker, vehiclePort, attackMission);
  sendUploadAndStart(otherKeyAttacker, vehiclePort, attackMission);
  settle();
  EXPECT_EQ(vehicle->vehicle().mission(), ownerMission);
  EXPECT_EQ(vehicle->vehicle().mode(), mav::VehicleMode::Idle);
  EXPECT_FALSE(vehicle->vehicle().armed());

  // Driving the owner's mission: a disarm (the emergency stop's force-disarm, too).
  QSignalSpy actions(&session, &LinkSession::actionFinished);
  session.startMission();
  ASSERT_TRUE(waitFor([&] { return actions.count() == 1; }));
  ASSERT_TRUE(actions.at(0).at(1).toBool()) << actions.at(0).at(2).toString().toStdString();
  ASSERT_EQ(vehicle->vehicle().mode(), mav::VehicleMode::Driving);
  for (Sender* attacker : {&unsignedAttacker, &otherKeyAttacker}) {
    attacker->send(vehiclePort, command(mav::MAV_CMD_COMPONENT_ARM_DISARM, 0));
    attacker->send(vehiclePort,
                   command(mav::MAV_CMD_COMPONENT_ARM_DISARM, 0, mav::kForceDisarmMagic));
  }
  settle();
  EXPECT_EQ(vehicle->vehicle().mode(), mav::VehicleMode::Driving);
  EXPECT_TRUE(vehicle->vehicle().armed());
  EXPECT_EQ(vehicle->vehicle().mission(), ownerMission);

  // The vehicle's decoder counted every attacking frame: per attacker MISSION_COUNT, 3 items,
  // MISSION_START and 2 disarms.
  const mav::DecoderStats& drops = vehicle->decoderStats();
  EXPECT_EQ(drops.unsignedDropped, 7u);
  EXPECT_EQ(drops.badSignature, 7u);
  EXPECT_EQ(drops.replayed + drops.staleTimestamp + drops.signedDropped, 0u);

  // The control: the same frames signed with the owner's key do take effect (the attack is
  // well-formed; only the key stops it).
  Sender ownerKeyHolder(255, 190, kOwnerKey);
  ownerKeyHolder.send(vehiclePort, command(mav::MAV_CMD_COMPONENT_ARM_DISARM, 0));
  EXPECT_TRUE(waitFor([&] { return vehicle->vehicle().mode() != mav::VehicleMode::Driving; }));
}

// The station has the key; before the vehicle speaks, a gimbal (verified, but no vehicle), a
// vehicle that does not sign and one that signs with another key send to its port: none is bound,
// the real vehicle is, and the others are then ignored (logged once each).
TEST(LinkSigning, TheStationBindsToTheVehicleWithTheKeyNotToWhoeverSpokeFirst) {
  const quint16 stationPort = freeUdpPort();
  LinkSession session;
  QSignalSpy log(&session, &LinkSession::logLine);
  session.setSigning(kOwnerKey);
  session.connectLink(udpConfig(stationPort));
  Sender gimbal(1, 154, kOwnerKey);
  Sender unsignedVehicle(2, 1);
  Sender otherKeyVehicle(3, 1, kOtherKey);
  mav::Heartbeat gimbalBeat;
  gimbalBeat.type = 26;  // MAV_TYPE_GIMBAL
  gimbalBeat.autopilot = mav::MAV_AUTOPILOT_INVALID;
  mav::Heartbeat vehicleBeat;
  vehicleBeat.type = mav::MAV_TYPE_GROUND_ROVER;
  vehicleBeat.autopilot = mav::MAV_AUTOPILOT_GENERIC;
  gimbal.send(stationPort, gimbalBeat);
  unsignedVehicle.send(stationPort, vehicleBeat);
  otherKeyVehicle.send(stationPort, vehicleBeat);
  settle(200);
  EXPECT_EQ(session.state(), LinkState::WaitingForVehicle);
  EXPECT_TRUE(session.vehicle().autopilot.isEmpty());

  const std::unique_ptr<VehicleLink> vehicle = udpVehicle(stationPort, kOwnerKey);
  ASSERT_TRUE(waitFor([&] { return session.state() == LinkState::Online; }));
  EXPECT_EQ(session.vehicle().system, 1);
  const QString bound = QStringLiteral("udp listen 127.0.0.1:%1: bound to 127.0.0.1:%2, the "
                                       "vehicle 1/1's address")
                            .arg(stationPort)
                            .arg(localPortOf(*vehicle));
  const auto linesWith = [&](const QString& part) {
    QStringList lines;
    for (const auto& args : log)
      if (args.at(0).toString().contains(part))
        lines << args.at(0).toString();
    return lines;
  };
  EXPECT_EQ(linesWith(QStringLiteral(": bound to ")), QStringList{bound});
  ASSERT_TRUE(uploadAccepted(session, missionOf(4, 0.0)));
  EXPECT_EQ(vehicle->vehicle().mission(), missionOf(4, 0.0));

  // Bound: the others' datagrams are dropped unread, each sender named once in the log.
  for (int i = 0; i < 3; ++i) {
    unsignedVehicle.send(stationPort, vehicleBeat);
    otherKeyVehicle.send(stationPort, vehicleBeat);
  }
  ASSERT_TRUE(waitFor([&] { return session.stats().ignoredDatagrams == 6; }));
  EXPECT_EQ(linesWith(QStringLiteral("ignoring datagrams from")).size(), 2);
  const LinkStats stats = session.stats();
  EXPECT_EQ(stats.unsignedDropped, 1u);  // before the binding; read by nobody after it
  EXPECT_EQ(stats.badSignature, 1u);
  EXPECT_EQ(stats.rejectedFrames(), 2u);
}

// Without a key the rule is the same: a gimbal's HEARTBEAT first does not take the port (the
// first datagram's sender used to be bound), the first vehicle does, a second one is ignored.
TEST(LinkSigning, WithoutAKeyTheFirstVehicleIsBoundNotTheFirstSender) {
  const quint16 stationPort = freeUdpPort();
  LinkSession session;
  QSignalSpy log(&session, &LinkSession::logLine);
  session.connectLink(udpConfig(stationPort));
  Sender gimbal(1, 154);
  mav::Heartbeat gimbalBeat;
  gimbalBeat.type = 26;
  gimbalBeat.autopilot = mav::MAV_AUTOPILOT_INVALID;
  gimbal.send(stationPort, gimbalBeat);
  settle(100);
  const std::unique_ptr<VehicleLink> vehicle = udpVehicle(stationPort, std::nullopt);
  ASSERT_TRUE(waitFor([&] { return session.state() == LinkState::Online; }));
  const std::unique_ptr<VehicleLink> second = udpVehicle(stationPort, std::nullopt, 2);
  ASSERT_TRUE(uploadAccepted(session, missionOf(6, 0.0)));
  EXPECT_EQ(vehicle->vehicle().mission(), missionOf(6, 0.0));
  EXPECT_TRUE(second->vehicle().mission().empty());
  EXPECT_EQ(session.vehicle().system, 1);
  int ignoredLines = 0;
  for (const auto& args : log)
    ignoredLines += args.at(0).toString().contains(
                        QStringLiteral("ignoring datagrams from 127.0.0.1:%1").arg(localPortOf(*second)))
                        ? 1
                        : 0;
  EXPECT_EQ(ignoredLines, 1);
  EXPECT_GT(session.stats().ignoredDatagrams, 0);
}

}  // namespace
}  // namespace bd
