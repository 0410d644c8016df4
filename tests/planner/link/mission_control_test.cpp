// SPDX-License-Identifier: MIT
// MissionControl (the station) against the simulated vehicle as each autopilot (ArduPilot Rover,
// PX4, generic), joined in memory at message level on a fake clock, with a per-direction filter
// that drops or duplicates messages: the upload with its read-back, the lost request, the
// duplicate item, the lost final ACK, NO_SPACE, the partial mission ArduPilot is left with, the
// arming refusal, the GCS-loss hold and the safe restart after an emergency stop.
#include "planner/link/mission_control.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "planner/link/vehicle_telemetry.h"
#include "planner/vehicle_sim/simulated_vehicle.h"
#include "tests/support/message_helpers.h"

namespace bd::mav {
namespace {

constexpr Millis kTick = 10;
const GeoDatum kDatum{47.397742, 8.545594, 30.0};  // a tilted map near Zurich

// An L of waypoints 0.5 m apart from (1, 1): a few metres of driving.
std::vector<Point2> route(int n = 12) {
  std::vector<Point2> p;
  for (int i = 0; i < n; ++i)
    p.push_back(i < n / 2 ? Point2{1.0 + 0.5 * i, 1.0} : Point2{1.0 + 0.5 * (n / 2 - 1), 1.0 + 0.5 * (i - n / 2 + 1)});
  return p;
}

// What to do with one message on its way: deliver, drop, or deliver twice.
enum class Fate { Deliver, Drop, Twice };
using Filter = std::function<Fate(const Message&)>;

class StationBench {
 public:
  explicit StationBench(Autopilot autopilot, VehicleOptions options = {})
      : vehicle([&] {
          options.autopilot = autopilot;
          options.datum = kDatum;
          options.initialPose = options.initialPose.value_or(Pose2{1.0, 1.0, 0.0});
          options.speedFactor = 4.0;
          return options;
        }()) {}

  void deliver() {
    for (int round = 0; round < 1000; ++round) {
      std::vector<Message> up = control.takeOutbox();
      for (const Message& m : up)
        pass(m, toVehicle, [&](const Message& x) { vehicle.handle(x, 255, 190, now); });
      std::vector<Message> down = vehicle.takeOutbox();
      for (const Message& m : down)
        pass(m, toStation, [&](const Message& x) { fromVehicle(x); });
      for (const ActionResult& r : control.takeResults())
        results.push_back(r);
      if (up.empty() && down.empty())
        return;
    }
  }

  void tick() {
    now += kTick;
    if (gcsHeartbeats && now >= nextGcsHeartbeat) {
      nextGcsHeartbeat = now + 1000;
      vehicle.handle(Heartbeat{0, MAV_TYPE_GCS, MAV_AUTOPILOT_INVALID, 0, MAV_STATE_ACTIVE}, 255,
                     190, now);
    }
    control.tick(now);
    vehicle.tick(now);
    deliver();
  }

  bool runUntil(const std::function<bool()>& done, Millis limit) {
    for (const Millis end = now + limit; now < end;) {
      if (done())
        return true;
      tick();
    }
    return done();
  }
  void runFor(Millis wall) {
    runUntil([] { return false; }, wall);
  }

  // The result of the next action of that kind, waiting up to `limit` ms.
  ActionResult await(Action action, Millis limit = 60'000) { return awaitFrom(mark, action, limit); }
  // From results[from] on.
  ActionResult awaitFrom(std::size_t from, Action action, Millis limit) {
    std::size_t seen = from;
    const bool got = runUntil(
        [&] {
          for (; seen < results.size(); ++seen)
            if (results[seen].action == action)
              return true;
          return false;
        },
        limit);
    if (!got)
      return {action, false, "no result within the limit"};
    return results[seen];
  }

  MissionEncoding encoding() const { return missionEncodingFor(vehicle.autopilot(), kDatum); }
  std::vector<MissionItemInt> mission(const std::vector<Point2>& path) const {
    return encodeMission(path, encoding());
  }
  ActionResult upload(const std::vector<Point2>& path) {
    runUntil([&] { return control.hasVehicle(); }, 2000);
    mark = results.size();
    control.upload(mission(path), encoding(), now);
    deliver();
    return await(Action::Upload, 120'000);
  }

  SimulatedVehicle vehicle;
  MissionControl control;
  Millis now = 0;
  Filter toVehicle, toStation;
  std::vector<ActionResult> results;
  std::size_t mark = 0;  // await looks from here: set before each action
  std::vector<Message> received;  // what reached the station
  bool gcsHeartbeats = true;
  Millis nextGcsHeartbeat = 0;

 private:
  void pass(const Message& m, const Filter& filter, const std::function<void(const Message&)>& to) {
    const Fate fate = filter ? filter(m) : Fate::Deliver;
    if (fate == Fate::Drop)
      return;
    to(m);
    if (fate == Fate::Twice)
      to(m);
  }
  void fromVehicle(const Message& m) {
    received.push_back(m);
    if (const auto* h = std::get_if<Heartbeat>(&m); h && isAutopilotHeartbeat(*h))
      control.onVehicleHeartbeat(*h, 1, 1, now);
    control.handle(m, 1, 1, now);
  }
};

// Drops the first message for which `match` holds, passes everything else.
Filter dropFirst(std::function<bool(const Message&)> match) {
  auto done = std::make_shared<bool>(false);
  return [=](const Message& m) {
    if (!*done && match(m)) {
      *done = true;
      return Fate::Drop;
    }
    return Fate::Deliver;
  };
}

template <class T>
std::vector<T> only(const std::vector<Message>& messages) {
  return testing::allOf<T>(messages);
}

class EveryAutopilot : public ::testing::TestWithParam<Autopilot> {};

TEST_P(EveryAutopilot, UploadIsStoredExactAndTheRobotDrivesItToTheEnd) {
  StationBench bench(GetParam());
  const std::vector<Point2> path = route();
  const ActionResult up = bench.upload(path);
  ASSERT_TRUE(up.ok) << up.message;
  EXPECT_EQ(bench.control.state(), MissionState::Ready);
  // What the vehicle holds is what was sent, in the integer units (degE7 or 0.1 mm).
  const std::vector<MissionItemInt> sent = bench.mission(path);
  ASSERT_EQ(bench.vehicle.mission().size(), sent.size());
  for (std::size_t i = bench.encoding().homeItem ? 1 : 0; i < sent.size(); ++i) {
    EXPECT_EQ(bench.vehicle.mission()[i].x, sent[i].x) << i;
    EXPECT_EQ(bench.vehicle.mission()[i].y, sent[i].y) << i;
    EXPECT_EQ(bench.vehicle.mission()[i].frame, GetParam() == Autopilot::Generic
                                                    ? MAV_FRAME_LOCAL_NED
                                                    : MAV_FRAME_GLOBAL_RELATIVE_ALT_INT);
  }
  bench.mark = bench.results.size();
  bench.control.start(bench.now);
  const ActionResult started = bench.await(Action::Start);
  ASSERT_TRUE(started.ok) << started.message;
  EXPECT_TRUE(bench.vehicle.armed());
  EXPECT_EQ(bench.vehicle.autopilotMode(), ModeKind::Auto);
  ASSERT_TRUE(bench.runUntil([&] { return bench.control.state() == MissionState::Done; }, 60'000))
      << missionStateName(bench.control.state());
  // Every waypoint reached, in order, in the vehicle's own numbering (ArduPilot from 1).
  std::vector<std::uint16_t> reached;
  for (const MissionItemReached& r : only<MissionItemReached>(bench.received))
    reached.push_back(r.seq);
  std::vector<std::uint16_t> expected;
  for (int i = 0; i < static_cast<int>(path.size()); ++i)
    expected.push_back(static_cast<std::uint16_t>(seqOfPathIndex(i, bench.encoding())));
  EXPECT_EQ(reached, expected);
  EXPECT_NEAR(bench.vehicle.pose().x, path.back().x, 0.05);
  EXPECT_NEAR(bench.vehicle.pose().y, path.back().y, 0.05);
}

INSTANTIATE_TEST_SUITE_P(MissionControl, EveryAutopilot,
                         ::testing::Values(Autopilot::ArduPilot, Autopilot::Px4,
                                           Autopilot::Generic),
                         [](const auto& info) { return std::string(autopilotName(info.param)); });

TEST(MissionControl, ArduPilotReRequestsALostRequestAndTheUploadGoesOn) {
  StationBench bench(Autopilot::ArduPilot);
  bench.toStation = dropFirst([](const Message& m) {
    const auto* r = std::get_if<MissionRequest>(&m);
    return r && r->seq == 5;
  });
  const Millis before = bench.now;
  const ActionResult up = bench.upload(route());
  ASSERT_TRUE(up.ok) << up.message;
  EXPECT_GE(bench.now - before, 1000);  // ArduPilot asked again after its 1 s
  EXPECT_EQ(bench.control.uploadStatus().nacks, 0);
}

TEST(MissionControl, AnInvalidSequenceNackDoesNotEndTheUpload) {
  StationBench bench(Autopilot::ArduPilot);
  // Item 3 arrives twice: ArduPilot answers the repeat with INVALID_SEQUENCE, transfer open.
  auto twice = std::make_shared<bool>(false);
  bench.toVehicle = [=](const Message& m) {
    const auto* item = std::get_if<MissionItemInt>(&m);
    if (item && item->seq == 3 && !*twice) {
      *twice = true;
      return Fate::Twice;
    }
    return Fate::Deliver;
  };
  const ActionResult up = bench.upload(route());
  ASSERT_TRUE(up.ok) << up.message;
  EXPECT_EQ(bench.control.uploadStatus().nacks, 1);
}

TEST(MissionControl, ALostFinalAckIsSettledByReadingTheMissionBack) {
  for (Autopilot autopilot : {Autopilot::ArduPilot, Autopilot::Px4}) {
    StationBench bench(autopilot);
    bench.toStation = dropFirst([](const Message& m) {
      const auto* a = std::get_if<MissionAck>(&m);
      return a && a->type == MAV_MISSION_ACCEPTED;
    });
    const ActionResult up = bench.upload(route());
    EXPECT_TRUE(up.ok) << autopilotName(autopilot) << ": " << up.message;
    EXPECT_EQ(bench.control.uploadStatus().state, UploadState::Unconfirmed);
    EXPECT_NE(up.message.find("read back exact"), std::string::npos) << up.message;
  }
}

TEST(MissionControl, NoSpaceSaysHowManyItemsAndChangesNothing) {
  StationBench bench(Autopilot::ArduPilot);
  ASSERT_TRUE(bench.upload(route()).ok);
  const std::vector<MissionItemInt> held = bench.vehicle.mission();
  std::vector<Point2> longPath;
  for (int i = 0; i < 800; ++i)
    longPath.push_back({1.0 + 0.01 * i, 1.0});
  const ActionResult up = bench.upload(longPath);
  EXPECT_FALSE(up.ok);
  EXPECT_NE(up.message.find("MAV_MISSION_NO_SPACE"), std::string::npos) << up.message;
  EXPECT_NE(up.message.find("801 items"), std::string::npos) << up.message;
  EXPECT_EQ(bench.vehicle.mission(), held);
}

// Mission A (12 waypoints) is held; then mission B (30 others) is uploaded and its upload breaks
// after B's tenth item. The result of B's upload.
ActionResult uploadAThenBreakB(StationBench& bench) {
  EXPECT_TRUE(bench.upload(route(12)).ok);
  bench.toVehicle = [](const Message& m) {
    const auto* item = std::get_if<MissionItemInt>(&m);
    return item && item->seq >= 10 ? Fate::Drop : Fate::Deliver;
  };
  std::vector<Point2> b = route(30);
  for (Point2& p : b)
    p.y += 0.2;
  return bench.upload(b);
}

TEST(MissionControl, Px4KeepsThePreviousMissionExactlyWhenAnUploadFails) {
  StationBench bench(Autopilot::Px4);
  const std::vector<MissionItemInt> a = bench.mission(route(12));
  const ActionResult up = uploadAThenBreakB(bench);
  EXPECT_FALSE(up.ok);
  EXPECT_EQ(bench.vehicle.mission().size(), a.size());
  EXPECT_TRUE(firstDifference(a, bench.vehicle.mission(), bench.encoding()).empty());  // A exactly
}

TEST(MissionControl, AnArduPilotLeftWithAPartialMissionIsCleared) {
  StationBench bench(Autopilot::ArduPilot);
  const ActionResult up = uploadAThenBreakB(bench);
  EXPECT_FALSE(up.ok);
  EXPECT_NE(up.message.find("partial mission was cleared"), std::string::npos) << up.message;
  EXPECT_TRUE(bench.vehicle.mission().empty());
  EXPECT_EQ(bench.control.state(), MissionState::Idle);
}

TEST(MissionControl, ARefusedArmingSaysTheVehiclesPreArmReason) {
  for (Autopilot autopilot : {Autopilot::ArduPilot, Autopilot::Px4}) {
    VehicleOptions options;
    options.prearmFailure = "Need Position Estimate";
    StationBench bench(autopilot, options);
    ASSERT_TRUE(bench.upload(route()).ok);
    bench.mark = bench.results.size();
    bench.control.start(bench.now);
    const ActionResult started = bench.await(Action::Start);
    EXPECT_FALSE(started.ok);
    const std::string word = autopilot == Autopilot::ArduPilot ? "PreArm: " : "Preflight Fail: ";
    EXPECT_NE(started.message.find(word + "Need Position Estimate"), std::string::npos)
        << started.message;
    EXPECT_FALSE(bench.vehicle.armed());
    EXPECT_EQ(bench.control.state(), MissionState::Ready);
  }
}

TEST(MissionControl, AfterAStopOrAnEmergencyStopStartAsksAndResumeDrivesOnNotBackToWaypoint1) {
  for (Autopilot autopilot : {Autopilot::ArduPilot, Autopilot::Px4, Autopilot::Generic})
  for (Action stopping : {Action::EmergencyStop, Action::Stop}) {
    SCOPED_TRACE(std::string(autopilotName(autopilot)) + ", " + actionName(stopping));
    StationBench bench(autopilot);
    const std::vector<Point2> path = route(16);
    ASSERT_TRUE(bench.upload(path).ok);
    bench.mark = bench.results.size();
    bench.control.start(bench.now);
    ASSERT_TRUE(bench.await(Action::Start).ok);
    ASSERT_TRUE(bench.runUntil([&] { return bench.control.currentIndex() >= 6; }, 60'000));
    // Heading for this waypoint when stopped (the vehicle's own count, from MISSION_CURRENT).
    const int headingFor = pathIndexOfSeq(bench.vehicle.currentWaypoint() +
                                              (bench.encoding().homeItem ? 1 : 0),
                                          bench.encoding());
    bench.mark = bench.results.size();
    if (stopping == Action::Stop)
      bench.control.stop(bench.now);
    else
      bench.control.emergencyStop(bench.now);
    const ActionResult stopped = bench.await(stopping);
    ASSERT_TRUE(stopped.ok) << stopped.message;
    EXPECT_EQ(bench.control.state(),
              stopping == Action::Stop ? MissionState::Holding : MissionState::EStopped);
    bench.runFor(1500);  // a stop brakes: wait until the robot stands
    const int stoppedBefore = bench.control.currentIndex();
    const Pose2 where = bench.vehicle.pose();
    // Start asks instead of driving.
    EXPECT_EQ(bench.control.startCheck(), MissionControl::StartCheck::NeedsChoice);
    bench.mark = bench.results.size();
    bench.control.start(bench.now);
    const ActionResult asked = bench.await(Action::Start);
    EXPECT_FALSE(asked.ok);
    EXPECT_NE(asked.message.find("Resume from waypoint"), std::string::npos) << asked.message;
    bench.runFor(3000);
    EXPECT_NEAR(bench.vehicle.pose().x, where.x, 1e-9);
    EXPECT_NEAR(bench.vehicle.pose().y, where.y, 1e-9);
    // Resume: drives on from the current waypoint; nothing before it is reached again.
    const std::size_t before = bench.received.size();
    bench.mark = bench.results.size();
    bench.control.resume(bench.now);
    const ActionResult resumed = bench.await(Action::Resume);
    ASSERT_TRUE(resumed.ok) << resumed.message;
    ASSERT_TRUE(bench.runUntil([&] { return bench.control.state() == MissionState::Done; }, 60'000));
    const std::vector<Message> after(bench.received.begin() + static_cast<std::ptrdiff_t>(before),
                                     bench.received.end());
    const std::vector<MissionItemReached> reached = only<MissionItemReached>(after);
    ASSERT_FALSE(reached.empty());
    // Braking may pass one more waypoint; none before the one it was heading for is driven to.
    EXPECT_GE(pathIndexOfSeq(reached.front().seq, bench.encoding()), headingFor);
    EXPECT_LE(pathIndexOfSeq(reached.front().seq, bench.encoding()), headingFor + 1);
    EXPECT_EQ(pathIndexOfSeq(reached.front().seq, bench.encoding()), stoppedBefore);
    EXPECT_EQ(pathIndexOfSeq(reached.back().seq, bench.encoding()),
              static_cast<int>(path.size()) - 1);
  }
}

TEST(MissionControl, TheVehicleHoldsWhenTheStationsHeartbeatStops) {
  for (Autopilot autopilot : {Autopilot::ArduPilot, Autopilot::Px4, Autopilot::Generic}) {
    SCOPED_TRACE(autopilotName(autopilot));
    VehicleOptions options;
    options.gcsFailsafeTimeout = 2.0;
    StationBench bench(autopilot, options);
    ASSERT_TRUE(bench.upload(route(16)).ok);
    bench.mark = bench.results.size();
    bench.control.start(bench.now);
    ASSERT_TRUE(bench.await(Action::Start).ok);
    bench.runFor(1000);
    bench.gcsHeartbeats = false;  // the station's heartbeat stops (its link goes one-way)
    ASSERT_TRUE(bench.runUntil([&] { return bench.vehicle.failsafe(); }, 4000));
    ASSERT_TRUE(bench.runUntil([&] { return bench.vehicle.velocity().v == 0.0; }, 3000));
    EXPECT_EQ(bench.vehicle.autopilotMode(), ModeKind::Hold);
    EXPECT_EQ(bench.control.state(), MissionState::Holding);
    const auto heartbeats = only<Heartbeat>(bench.received);
    EXPECT_EQ(heartbeats.back().systemStatus, MAV_STATE_CRITICAL);
  }
}

// ArduPilot streams its position at 1 Hz (AP_MAV_DEFAULT_STREAM_RATE_POSITION) until asked for
// more with SET_MESSAGE_INTERVAL; it never sends ODOMETRY and denies a rate for it.
TEST(SimulatedAutopilot, StreamsTheRequestedRatesAndThePoseThroughTheDatum) {
  StationBench bench(Autopilot::ArduPilot);
  const auto countIn = [&](Millis wall) {
    const std::size_t before = bench.received.size();
    bench.runFor(wall);
    const std::vector<Message> window(bench.received.begin() + static_cast<std::ptrdiff_t>(before),
                                      bench.received.end());
    return only<GlobalPositionInt>(window).size();
  };
  bench.runFor(500);
  EXPECT_NEAR(static_cast<double>(countIn(3000)), 3.0, 1.0);
  EXPECT_TRUE(only<Odometry>(bench.received).empty());
  const auto ask = [&](std::uint32_t id) {
    const std::size_t before = bench.received.size();
    bench.vehicle.handle(CommandLong{1, 1, MAV_CMD_SET_MESSAGE_INTERVAL, 0,
                                     static_cast<float>(id), 100000.0f},
                         255, 190, bench.now);
    bench.deliver();
    const std::vector<Message> answer(bench.received.begin() + static_cast<std::ptrdiff_t>(before),
                                      bench.received.end());
    const auto acks = only<CommandAck>(answer);
    return acks.empty() ? -1 : acks.front().result;
  };
  EXPECT_EQ(ask(33), MAV_RESULT_ACCEPTED);
  EXPECT_EQ(ask(331), MAV_RESULT_DENIED);
  EXPECT_NEAR(static_cast<double>(countIn(3000)), 30.0, 1.0);
  // The pose reported is the vehicle's, through the datum: to the degE7 step (~1 cm).
  const LocalTangentPlane plane(kDatum);
  const GlobalPositionInt last = only<GlobalPositionInt>(bench.received).back();
  const Point2 p = mapPointOf(last, plane);
  EXPECT_NEAR(p.x, bench.vehicle.pose().x, 0.012);
  EXPECT_NEAR(p.y, bench.vehicle.pose().y, 0.012);
  const Attitude attitude = only<Attitude>(bench.received).back();
  EXPECT_NEAR(wrapAngle(mapThetaOf(attitude, plane) - bench.vehicle.pose().theta), 0.0, 1e-6);
}

TEST(Autopilot, OnlyAnAutopilotsHeartbeatIsTheVehicle) {
  EXPECT_TRUE(isAutopilotHeartbeat({0, MAV_TYPE_GROUND_ROVER, MAV_AUTOPILOT_ARDUPILOTMEGA}));
  EXPECT_TRUE(isAutopilotHeartbeat({0, MAV_TYPE_GROUND_ROVER, MAV_AUTOPILOT_PX4}));
  EXPECT_TRUE(isAutopilotHeartbeat({0, MAV_TYPE_GROUND_ROVER, MAV_AUTOPILOT_GENERIC}));
  EXPECT_FALSE(isAutopilotHeartbeat({0, MAV_TYPE_GIMBAL, MAV_AUTOPILOT_INVALID}));
  EXPECT_FALSE(isAutopilotHeartbeat({0, MAV_TYPE_GIMBAL, MAV_AUTOPILOT_ARDUPILOTMEGA}));
  EXPECT_FALSE(isAutopilotHeartbeat({0, MAV_TYPE_ONBOARD_CONTROLLER, MAV_AUTOPILOT_INVALID}));
  EXPECT_FALSE(isAutopilotHeartbeat({0, MAV_TYPE_GCS, MAV_AUTOPILOT_INVALID}));
}

TEST(Autopilot, ModesAreReadAsEachAutopilotWritesThem) {
  // ArduPilot Rover: custom_mode is the mode number (Rover/mode.h).
  VehicleStatus s = vehicleStatusOf({10, MAV_TYPE_GROUND_ROVER, MAV_AUTOPILOT_ARDUPILOTMEGA, 129});
  EXPECT_EQ(s.mode, ModeKind::Auto);
  EXPECT_TRUE(s.armed);
  EXPECT_EQ(s.modeName, "AUTO");
  EXPECT_EQ(vehicleStatusOf({4, MAV_TYPE_GROUND_ROVER, MAV_AUTOPILOT_ARDUPILOTMEGA, 1}).mode,
            ModeKind::Hold);
  // PX4: main mode in byte 2, sub mode in byte 3 (px4_custom_mode.h).
  s = vehicleStatusOf({0x04040000, MAV_TYPE_GROUND_ROVER, MAV_AUTOPILOT_PX4, 1});
  EXPECT_EQ(s.mode, ModeKind::Auto);
  EXPECT_EQ(s.modeName, "AUTO MISSION");
  EXPECT_FALSE(s.armed);
  EXPECT_EQ(vehicleStatusOf({0x03040000, MAV_TYPE_GROUND_ROVER, MAV_AUTOPILOT_PX4, 1}).mode,
            ModeKind::Hold);
  // DO_SET_MODE as each reads it.
  const CommandLong ap = *setModeCommand(Autopilot::ArduPilot, ModeKind::Hold);
  EXPECT_EQ(ap.command, MAV_CMD_DO_SET_MODE);
  EXPECT_EQ(ap.param1, 1.0f);
  EXPECT_EQ(ap.param2, 4.0f);
  const CommandLong px4 = *setModeCommand(Autopilot::Px4, ModeKind::Auto);
  EXPECT_EQ(px4.param2, 4.0f);
  EXPECT_EQ(px4.param3, 4.0f);
  EXPECT_EQ(requestedCustomMode(Autopilot::Px4, px4), 0x04040000u);
  EXPECT_FALSE(setModeCommand(Autopilot::Generic, ModeKind::Auto).has_value());
}

}  // namespace
}  // namespace bd::mav
