// SPDX-License-Identifier: MIT
// The mission protocol end to end over bytes: uploader and receiver, each behind the MAVLink 2
// codec, with a fault injector in each direction (tests/support/fault_injector.h), on a fake clock.
#include <gtest/gtest.h>

#include <iostream>
#include <memory>

#include "planner/link/autopilot.h"
#include "planner/link/frame_codec.h"
#include "planner/link/mission_downloader.h"
#include "planner/link/mission_items.h"
#include "planner/link/mission_receiver.h"
#include "planner/link/mission_uploader.h"
#include "planner/vehicle_sim/simulated_vehicle.h"
#include "planner/optimizers/random.h"
#include "tests/support/fault_injector.h"

namespace bd::mav {
namespace {

constexpr std::uint8_t kGcsSystem = 255, kGcsComponent = 190;
constexpr std::uint8_t kVehicleSystem = 1, kVehicleComponent = 1;

// A random walk of n waypoints in the map frame (metres), 0.1 .. 1 m apart.
std::vector<MissionItemInt> randomMission(int n, std::uint64_t seed) {
  Random random(seed);
  std::vector<Point2> path;
  Point2 p{12.3456, -7.8912};
  for (int i = 0; i < n; ++i) {
    path.push_back(p);
    const double a = random.uniform() * 2 * M_PI, d = 0.1 + 0.9 * random.uniform();
    p = p + Point2{std::cos(a), std::sin(a)} * d;
  }
  return missionFromWorldPath(path, kVehicleSystem, kVehicleComponent);
}

// One end of the link: what it sends is encoded, what it receives decoded.
struct Wire {
  Wire(std::uint8_t system, std::uint8_t component) : encoder(system, component) {}
  FrameEncoder encoder;
  FrameDecoder decoder;
};

// Both directions of a faulty link, one millisecond at a time.
class FaultyLink {
 public:
  FaultyLink(FaultRates rates, std::uint64_t seed)
      : m_up(rates, seed), m_down(rates, seed * 7919 + 1) {}

  // The vehicle side's decoder starts afresh (a restarted vehicle).
  void restartVehicle() { m_vehicle = std::make_unique<Wire>(kVehicleSystem, kVehicleComponent); }

  // One millisecond: what arrived (sent one step ago) is handled, then the timers run, then
  // what both sides have to say goes on the wire (1 ms latency each way).
  template <class Gcs, class Vehicle>
  void step(Gcs& gcs, Vehicle& vehicle, Millis now) {
    deliver(m_toVehicle, m_up, *m_vehicle, now,
            [&](const Message& m, const Frame& f) { vehicle.handle(m, f.sysid, f.compid, now); });
    deliver(m_toGcs, m_down, m_gcs, now,
            [&](const Message& m, const Frame& f) { gcs.handle(m, f.sysid, f.compid, now); });
    gcs.tick(now);
    vehicle.tick(now);
    send(gcs.takeOutbox(), m_gcs, m_toVehicle);
    send(vehicle.takeOutbox(), *m_vehicle, m_toGcs);
  }

  const FaultInjector& up() const { return m_up; }
  const FaultInjector& down() const { return m_down; }
  std::uint64_t badCrc() const {
    return m_gcs.decoder.stats().badCrc + m_vehicle->decoder.stats().badCrc;
  }
  std::uint64_t bytes() const { return m_bytes; }

 private:
  void send(const std::vector<Message>& messages, Wire& from, std::vector<std::uint8_t>& wire) {
    for (const Message& m : messages)
      from.encoder.encode(m, wire);
  }

  template <class Deliver>
  void deliver(std::vector<std::uint8_t>& sent, FaultInjector& faults, Wire& to, Millis now,
               Deliver handle) {
    m_bytes += sent.size();
    std::vector<std::uint8_t> arrived = faults.process(sent, now);
    sent.clear();
    const std::vector<std::uint8_t> late = faults.release(now);
    arrived.insert(arrived.end(), late.begin(), late.end());
    for (const Frame& frame : to.decoder.push(arrived))
      if (const auto message = decodeMessage(frame))
        handle(*message, frame);
  }

  FaultInjector m_up, m_down;
  Wire m_gcs{kGcsSystem, kGcsComponent};
  std::unique_ptr<Wire> m_vehicle = std::make_unique<Wire>(kVehicleSystem, kVehicleComponent);
  std::vector<std::uint8_t> m_toVehicle, m_toGcs;  // on the wire, arriving next step
  std::uint64_t m_bytes = 0;
};

// Steps until the workstation side is done (or the limit); returns the time it was done. One more
// step lets the last answers arrive.
template <class Gcs>
Millis runUntilDone(FaultyLink& link, Gcs& gcs, MissionReceiver& vehicle, Millis now,
                    Millis limit) {
  for (; now < limit; ++now) {
    link.step(gcs, vehicle, now);
    if (!gcs.busy())
      break;
  }
  link.step(gcs, vehicle, now + 1);
  return now;
}

const FaultRates kHarsh{.corruptByte = 0.01, .dropFrame = 0.05};

class ThousandWaypoints : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(ThousandWaypoints, ArriveExactThroughCorruptBytesAndDroppedFrames) {
  const std::uint64_t seed = GetParam();
  const auto items = randomMission(1000, seed);
  FaultyLink link(kHarsh, seed);
  MissionUploader gcs;
  MissionReceiver vehicle(kVehicleSystem, kVehicleComponent);
  gcs.start(items, 0);
  const Millis done = runUntilDone(link, gcs, vehicle, 0, 3'600'000);
  ASSERT_EQ(gcs.status().state, UploadState::Accepted) << describe(gcs.status());
  EXPECT_EQ(vehicle.mission(), items);
  EXPECT_EQ(vehicle.acceptedCount(), 1u);
  // The faults did happen, in both directions, and the decoder caught the corrupted frames.
  EXPECT_GT(link.up().counts().framesDropped, 0u);
  EXPECT_GT(link.down().counts().framesDropped, 0u);
  EXPECT_GT(link.up().counts().bytesCorrupted, 0u);
  EXPECT_GT(link.down().counts().bytesCorrupted, 0u);
  EXPECT_GT(link.badCrc(), 0u);
  std::cout << "[ measured ] seed " << seed << ": accepted after " << done << " ms (fake clock), "
            << gcs.status().resends << " resends, frames dropped up/down "
            << link.up().counts().framesDropped << "/" << link.down().counts().framesDropped
            << ", bad CRC " << link.badCrc() << ", " << link.bytes() << " bytes sent\n";

  // Read it back over the same faulty link.
  MissionDownloader reader;
  reader.start(done + 2);
  runUntilDone(link, reader, vehicle, done + 2, done + 3'600'000);
  ASSERT_EQ(reader.status().state, DownloadState::Accepted) << describe(reader.status());
  ASSERT_EQ(reader.items().size(), items.size());
  EXPECT_EQ(worldPathOf(reader.items()), worldPathOf(items));
}

INSTANTIATE_TEST_SUITE_P(Seeds, ThousandWaypoints, ::testing::Values(1, 2, 3, 4, 5, 6, 7, 8));

TEST(MissionOverFaultyLink, ADeadLinkFailsWithHandshakeTimeoutWithinTheRetryBudget) {
  FaultyLink link({.dropFrame = 1.0}, 11);
  const UploadOptions options;
  MissionUploader gcs(options);
  MissionReceiver vehicle(kVehicleSystem, kVehicleComponent);
  const Millis start = 5000;
  gcs.start(randomMission(20, 11), start);
  const Millis done = runUntilDone(link, gcs, vehicle, start, start + 60'000);
  EXPECT_EQ(gcs.status().state, UploadState::Failed);
  EXPECT_EQ(gcs.status().error, UploadError::HandshakeTimeout);
  EXPECT_EQ(gcs.status().resends, options.maxRetries);
  // The COUNT and its retries, each waiting one handshake timeout; the loop ticks every 1 ms.
  const Millis budget = (options.maxRetries + 1) * options.handshakeTimeout;
  EXPECT_GE(done - start, budget);  // it did wait for every retry
  EXPECT_LE(done - start, budget);
  EXPECT_FALSE(vehicle.receiving());
  EXPECT_EQ(link.up().counts().framesDropped, 6u);
  std::cout << "[ measured ] dead link: " << describe(gcs.status()) << " after " << done - start
            << " ms (budget " << budget << " ms)\n";
}

// A power cycle mid-upload: the upload fails by timeout and is not started again unasked (the
// restarted vehicle sees no new MISSION_COUNT, so it holds nothing). That a vehicle keeps its old
// mission whole when an upload breaks is AnUploadBrokenAfterItem300LeavesThePreviousMissionExactly's claim.
TEST(MissionOverFaultyLink, AVehicleRestartedMidUploadTimesOutAndIsNotSentAgainUnasked) {
  FaultyLink link({.corruptByte = 0.002, .dropFrame = 0.01}, 21);
  const UploadOptions options;
  MissionUploader gcs(options);
  auto vehicle = std::make_unique<MissionReceiver>(kVehicleSystem, kVehicleComponent);
  const auto items = randomMission(1000, 21);
  gcs.start(items, 0);
  Millis now = 0;
  while (gcs.busy() && vehicle->expectedItem() < 400)
    link.step(gcs, *vehicle, now++);
  ASSERT_TRUE(vehicle->receiving());
  // Power cycle: a new receiver (nothing in memory) and a new decoder, the same wire.
  vehicle = std::make_unique<MissionReceiver>(kVehicleSystem, kVehicleComponent);
  link.restartVehicle();
  const Millis restart = now;
  const Millis done = runUntilDone(link, gcs, *vehicle, now, now + 60'000);
  EXPECT_EQ(gcs.status().state, UploadState::Failed);
  EXPECT_EQ(gcs.status().error, UploadError::ItemTimeout);
  EXPECT_GE(gcs.status().failedItem, 399);
  // The uploader never re-sends an item unasked: it gives up one itemTimeout after the last
  // request it answered, which came before the restart.
  EXPECT_LE(done - restart, options.itemTimeout);
  EXPECT_NE(describe(gcs.status()).find("timeout at item"), std::string::npos);
  EXPECT_TRUE(vehicle->mission().empty());
  EXPECT_FALSE(vehicle->receiving());
  EXPECT_EQ(vehicle->acceptedCount(), 0u);
  std::cout << "[ measured ] restarted vehicle: " << describe(gcs.status()) << ", "
            << done - restart << " ms after the restart\n";
}

// All or nothing, as the generic receiver promises: mission A is held; mission B's upload stops
// after item 300 (the station goes silent: its uploader is replaced by an idle one); the vehicle
// gives up on B and holds A, item for item.
TEST(MissionOverFaultyLink, AnUploadBrokenAfterItem300LeavesThePreviousMissionExactly) {
  FaultyLink link({.corruptByte = 0.002, .dropFrame = 0.01}, 51);
  MissionReceiver vehicle(kVehicleSystem, kVehicleComponent);
  MissionUploader gcs;
  const auto a = randomMission(200, 51);
  gcs.start(a, 0);
  Millis now = runUntilDone(link, gcs, vehicle, 0, 600'000);
  ASSERT_EQ(gcs.status().state, UploadState::Accepted) << describe(gcs.status());
  ASSERT_EQ(vehicle.mission(), a);
  const auto b = randomMission(1000, 52);
  gcs.start(b, ++now);
  while (gcs.busy() && vehicle.expectedItem() < 300)
    link.step(gcs, vehicle, now++);
  ASSERT_TRUE(vehicle.receiving());
  ASSERT_GE(vehicle.expectedItem(), 300);
  MissionUploader silent;  // the station is gone: nobody answers the vehicle's requests
  const Millis silentFrom = now;
  while (vehicle.receiving() && now < silentFrom + 60'000)
    link.step(silent, vehicle, now++);
  EXPECT_FALSE(vehicle.receiving());
  EXPECT_LE(now - silentFrom, 6000);  // 39 re-requests 125 ms apart, then the cancel
  EXPECT_EQ(vehicle.mission(), a);    // A, exactly: nothing of B
  EXPECT_EQ(vehicle.acceptedCount(), 1u);
}

TEST(MissionOverFaultyLink, ARejectedUploadLeavesThePreviousMission) {
  FaultyLink link(kHarsh, 31);
  MissionReceiver vehicle(kVehicleSystem, kVehicleComponent, ReceiverOptions{.capacity = 200});
  MissionUploader gcs;
  const auto first = randomMission(150, 31);
  gcs.start(first, 0);
  Millis now = runUntilDone(link, gcs, vehicle, 0, 600'000);
  ASSERT_EQ(gcs.status().state, UploadState::Accepted) << describe(gcs.status());
  now += 2;
  gcs.start(randomMission(1000, 32), now);
  runUntilDone(link, gcs, vehicle, now, now + 600'000);
  EXPECT_EQ(gcs.status().state, UploadState::Failed);
  EXPECT_EQ(gcs.status().error, UploadError::Rejected);
  EXPECT_EQ(gcs.status().result, MAV_MISSION_NO_SPACE);
  EXPECT_EQ(describe(gcs.status()), "rejected by the vehicle: MAV_MISSION_NO_SPACE (4)");
  EXPECT_EQ(vehicle.mission(), first);
  EXPECT_EQ(vehicle.acceptedCount(), 1u);
}

}  // namespace
}  // namespace bd::mav

namespace bd::mav {
namespace {

// The same link to a receiver that behaves as ArduPilot's (receiverOptionsFor: re-requests after
// 1 s, INVALID_SEQUENCE for a repeat, gives up 8 s after its last good item, global items and a
// home at seq 0, stored in place): 500 global waypoints through corrupted bytes and dropped frames
// arrive exact, and a read-back (home aside) is what was sent. Milder faults than kHarsh: with 42 %
// of item frames lost, ArduPilot's own 8 s give-up would end most 1,000-item uploads.
TEST(MissionOverFaultyLink, GlobalWaypointsReachAnArduPilotReceiverExact) {
  const GeoDatum datum{-35.363261, 149.165230, 15.0};  // ArduPilot SITL's home
  MissionEncoding encoding = missionEncodingFor(Autopilot::ArduPilot, datum);
  std::vector<Point2> path = worldPathOf(randomMission(500, 41));
  const std::vector<MissionItemInt> items = encodeMission(path, encoding);
  FaultyLink link({.corruptByte = 0.002, .dropFrame = 0.01}, 41);
  MissionUploader gcs;
  MissionReceiver vehicle(kVehicleSystem, kVehicleComponent,
                          receiverOptionsFor(Autopilot::ArduPilot));
  gcs.start(items, 0);
  const Millis done = runUntilDone(link, gcs, vehicle, 0, 3'600'000);
  ASSERT_EQ(gcs.status().state, UploadState::Accepted) << describe(gcs.status());
  EXPECT_EQ(vehicle.mission(), items);
  EXPECT_GT(link.badCrc(), 0u);
  MissionDownloader reader;
  reader.start(done + 2);
  runUntilDone(link, reader, vehicle, done + 2, done + 3'600'000);
  ASSERT_EQ(reader.status().state, DownloadState::Accepted) << describe(reader.status());
  EXPECT_EQ(firstDifference(items, reader.items(), encoding), "");
  std::cout << "[ measured ] ArduPilot receiver, 500 global waypoints: accepted after " << done
            << " ms (fake clock), " << gcs.status().nacks << " INVALID_SEQUENCE, "
            << gcs.status().repeats << " re-requests answered\n";
}

}  // namespace
}  // namespace bd::mav
