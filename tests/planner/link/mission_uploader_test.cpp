// SPDX-License-Identifier: MIT
#include "planner/link/mission_uploader.h"

#include <gtest/gtest.h>

#include "planner/core/input_error.h"
#include "tests/support/message_helpers.h"

namespace bd::mav {
namespace {

using testing::ackOf;
using testing::requestFor;
using testing::single;
using testing::straightMission;

constexpr std::uint8_t kVehicle = 1, kAutopilot = 1;

class MissionUploaderTest : public ::testing::Test {
 protected:
  void fromVehicle(const Message& m) { uploader.handle(m, kVehicle, kAutopilot, now); }
  void at(Millis t) {
    now = t;
    uploader.tick(now);
  }
  // Starts a 4-item upload at t = 0 and takes the COUNT.
  void startFour() {
    uploader.start(straightMission(4), now);
    uploader.takeOutbox();
  }
  std::vector<Message> out() { return uploader.takeOutbox(); }

  Millis now = 0;
  MissionUploader uploader;
};

TEST_F(MissionUploaderTest, StartSendsTheCountToTheVehicle) {
  uploader.start(straightMission(4), now);
  const auto count = single<MissionCount>(out());
  EXPECT_EQ(count.count, 4);
  EXPECT_EQ(count.targetSystem, 1);
  EXPECT_EQ(count.targetComponent, 1);
  EXPECT_EQ(count.missionType, MAV_MISSION_TYPE_MISSION);
  EXPECT_TRUE(uploader.busy());
  EXPECT_EQ(uploader.status().state, UploadState::InProgress);
  EXPECT_EQ(uploader.status().total, 4);
  EXPECT_EQ(uploader.status().acknowledged, 0);
}

TEST_F(MissionUploaderTest, HandshakeTimeoutResendsTheCountFiveTimesThenFails) {
  startFour();
  for (int retry = 1; retry <= 5; ++retry) {
    at(retry * 1500 - 1);
    EXPECT_TRUE(out().empty()) << retry;
    at(retry * 1500);
    EXPECT_EQ(single<MissionCount>(out()).count, 4) << retry;
  }
  at(6 * 1500 - 1);
  EXPECT_TRUE(uploader.busy());
  at(6 * 1500);
  EXPECT_TRUE(out().empty());
  EXPECT_EQ(uploader.status().state, UploadState::Failed);
  EXPECT_EQ(uploader.status().error, UploadError::HandshakeTimeout);
  EXPECT_EQ(uploader.status().resends, 5);
  EXPECT_EQ(describe(uploader.status()),
            "timeout: the vehicle did not answer MISSION_COUNT (6 attempts)");
}

TEST_F(MissionUploaderTest, EachRequestIsAnsweredWithThatItem) {
  startFour();
  for (int k = 0; k < 4; ++k) {
    now += 10;
    fromVehicle(requestFor(k));
    const auto item = single<MissionItemInt>(out());
    EXPECT_EQ(item.seq, k);
    EXPECT_EQ(item.x, 10000 * k);
    EXPECT_EQ(uploader.status().acknowledged, k);  // a request for k confirms 0..k-1
  }
  fromVehicle(ackOf(MAV_MISSION_ACCEPTED));
  EXPECT_EQ(uploader.status().state, UploadState::Accepted);
  EXPECT_EQ(uploader.status().acknowledged, 4);
  EXPECT_FALSE(uploader.busy());
  EXPECT_EQ(describe(uploader.status()), "accepted by the vehicle: 4 items");
}

TEST_F(MissionUploaderTest, TheDeprecatedMissionRequestIsAnsweredToo) {
  startFour();
  MissionRequest request;
  request.targetSystem = 255;
  request.seq = 2;
  fromVehicle(request);
  EXPECT_EQ(single<MissionItemInt>(out()).seq, 2);
}

TEST_F(MissionUploaderTest, OutOfOrderAndDuplicateRequestsGetTheRequestedItem) {
  startFour();
  for (int k : {0, 1, 1, 0, 3, 2, 2}) {
    fromVehicle(requestFor(k));
    EXPECT_EQ(single<MissionItemInt>(out()).seq, k);
  }
  EXPECT_EQ(uploader.status().acknowledged, 3);  // the highest confirmation holds
  EXPECT_TRUE(uploader.busy());
}

TEST_F(MissionUploaderTest, ItemsCarrySeqAndTheVehicleAddress) {
  UploadOptions options;
  options.targetSystem = 42;
  options.targetComponent = 7;
  MissionUploader other(options);
  auto items = straightMission(3);
  for (auto& item : items)
    item.seq = 99, item.targetSystem = 0;
  other.start(items, 0);
  other.takeOutbox();
  other.handle(requestFor(2), 42, 7, 0);
  const auto item = single<MissionItemInt>(other.takeOutbox());
  EXPECT_EQ(item.seq, 2);
  EXPECT_EQ(item.targetSystem, 42);
  EXPECT_EQ(item.targetComponent, 7);
}

TEST_F(MissionUploaderTest, ARequestPastTheEndCancelsWithAnError) {
  startFour();
  fromVehicle(requestFor(4));
  const auto ack = single<MissionAck>(out());
  EXPECT_EQ(ack.type, MAV_MISSION_INVALID_SEQUENCE);
  EXPECT_EQ(ack.targetSystem, 1);
  EXPECT_EQ(uploader.status().error, UploadError::InvalidRequest);
  EXPECT_EQ(uploader.status().failedItem, 4);
  EXPECT_EQ(describe(uploader.status()), "the vehicle requested item 4 of a mission of 4 items");
}

TEST_F(MissionUploaderTest, ItemsAreNeverResentUnaskedAndSilenceFailsAtTheLastItemSent) {
  startFour();
  now = 100;
  fromVehicle(requestFor(0));
  fromVehicle(requestFor(1));
  out();
  // The vehicle re-requests what it misses (ArduPilot after 1 s): the uploader only waits.
  at(100 + 9999);
  EXPECT_TRUE(out().empty());
  EXPECT_TRUE(uploader.busy());
  at(100 + 10000);
  EXPECT_EQ(uploader.status().state, UploadState::Failed);
  EXPECT_EQ(uploader.status().error, UploadError::ItemTimeout);
  EXPECT_EQ(uploader.status().failedItem, 1);
  EXPECT_EQ(uploader.status().acknowledged, 1);
  EXPECT_EQ(uploader.status().resends, 0);
  EXPECT_EQ(describe(uploader.status()),
            "timeout at item 1 of 4 (the vehicle stopped asking for items)");
}

TEST_F(MissionUploaderTest, EveryRequestIsAnsweredAtOnceAndRestartsTheWait) {
  startFour();
  fromVehicle(requestFor(0));
  out();
  now = 9000;
  fromVehicle(requestFor(0));  // the vehicle asks again (its item was lost)
  EXPECT_EQ(single<MissionItemInt>(out()).seq, 0);
  EXPECT_EQ(uploader.status().repeats, 1);
  at(9000 + 9999);
  EXPECT_TRUE(uploader.busy());
  now = 18000;
  fromVehicle(requestFor(1));
  EXPECT_EQ(single<MissionItemInt>(out()).seq, 1);
  at(18000 + 10000);
  EXPECT_EQ(uploader.status().error, UploadError::ItemTimeout);
}

TEST_F(MissionUploaderTest, AnInvalidSequenceNackDoesNotEndTheUpload) {
  startFour();
  fromVehicle(requestFor(0));
  fromVehicle(requestFor(1));
  fromVehicle(ackOf(MAV_MISSION_INVALID_SEQUENCE));  // ArduPilot, to a duplicate of item 0
  EXPECT_TRUE(uploader.busy());
  EXPECT_EQ(uploader.status().nacks, 1);
  out();
  fromVehicle(requestFor(2));
  EXPECT_EQ(single<MissionItemInt>(out()).seq, 2);
  fromVehicle(requestFor(3));
  fromVehicle(ackOf(MAV_MISSION_ACCEPTED));
  EXPECT_EQ(uploader.status().state, UploadState::Accepted);
}

TEST_F(MissionUploaderTest, TheLastItemIsSentAgainOnlyWhenTheVehicleAsks) {
  startFour();
  for (int k = 0; k < 4; ++k)
    fromVehicle(requestFor(k));
  out();
  at(250);
  EXPECT_TRUE(out().empty());
  fromVehicle(requestFor(3));
  EXPECT_EQ(single<MissionItemInt>(out()).seq, 3);
  fromVehicle(ackOf(MAV_MISSION_ACCEPTED));
  EXPECT_EQ(uploader.status().state, UploadState::Accepted);
}

TEST_F(MissionUploaderTest, NoFinalAckLeavesTheUploadUnconfirmed) {
  startFour();
  for (int k = 0; k < 4; ++k)
    fromVehicle(requestFor(k));
  at(2999);
  EXPECT_TRUE(uploader.busy());
  at(3000);
  EXPECT_EQ(uploader.status().state, UploadState::Unconfirmed);
  EXPECT_FALSE(uploader.busy());
  EXPECT_EQ(describe(uploader.status()),
            "all 4 items sent, no final MISSION_ACK ACCEPTED (the vehicle may hold the mission: "
            "read it back)");
}

TEST_F(MissionUploaderTest, AnErrorAnsweringTheLastItemLeavesTheUploadUnconfirmed) {
  // ArduPilot answers an item that arrives after it completed the transfer with MAV_MISSION_ERROR
  // (GCS_MAVLINK::handle_mission_item): our last item came twice and the ACCEPTED was lost.
  startFour();
  for (int k = 0; k < 4; ++k)
    fromVehicle(requestFor(k));
  fromVehicle(ackOf(MAV_MISSION_ERROR));
  EXPECT_EQ(uploader.status().state, UploadState::Unconfirmed);
  EXPECT_EQ(uploader.status().result, MAV_MISSION_ERROR);
}

TEST_F(MissionUploaderTest, AnAckWithAnErrorRejectsTheUpload) {
  startFour();
  fromVehicle(requestFor(0));
  fromVehicle(ackOf(MAV_MISSION_NO_SPACE));
  EXPECT_EQ(uploader.status().state, UploadState::Failed);
  EXPECT_EQ(uploader.status().error, UploadError::Rejected);
  EXPECT_EQ(uploader.status().result, MAV_MISSION_NO_SPACE);
  EXPECT_EQ(describe(uploader.status()), "rejected by the vehicle: MAV_MISSION_NO_SPACE (4)");
  out();
  at(10000);  // no more retries once failed
  EXPECT_TRUE(out().empty());
}

TEST_F(MissionUploaderTest, AnAcceptedAckBeforeTheLastItemIsStale) {
  startFour();
  fromVehicle(ackOf(MAV_MISSION_ACCEPTED));  // e.g. a late ACK of the previous upload
  EXPECT_TRUE(uploader.busy());
  fromVehicle(requestFor(0));
  fromVehicle(requestFor(1));
  fromVehicle(ackOf(MAV_MISSION_ACCEPTED));
  EXPECT_TRUE(uploader.busy());
  EXPECT_EQ(uploader.status().acknowledged, 1);
}

TEST_F(MissionUploaderTest, MessagesFromOtherSystemsOrForOtherStationsAreIgnored) {
  startFour();
  uploader.handle(requestFor(0), 2, kAutopilot, now);  // another vehicle
  EXPECT_TRUE(out().empty());
  auto forOther = requestFor(0);
  forOther.targetSystem = 254;  // another ground station
  fromVehicle(forOther);
  EXPECT_TRUE(out().empty());
  auto fence = requestFor(0);
  fence.missionType = 1;  // MAV_MISSION_TYPE_FENCE
  fromVehicle(fence);
  EXPECT_TRUE(out().empty());
  uploader.handle(ackOf(MAV_MISSION_ERROR), 2, kAutopilot, now);
  EXPECT_TRUE(uploader.busy());
  auto broadcast = requestFor(0);
  broadcast.targetSystem = 0;
  fromVehicle(broadcast);
  EXPECT_EQ(single<MissionItemInt>(out()).seq, 0);
}

TEST_F(MissionUploaderTest, CancelTellsTheVehicle) {
  startFour();
  fromVehicle(requestFor(0));
  out();
  uploader.cancel(now);
  const auto ack = single<MissionAck>(out());
  EXPECT_EQ(ack.type, MAV_MISSION_OPERATION_CANCELLED);
  EXPECT_EQ(ack.targetSystem, 1);
  EXPECT_EQ(uploader.status().error, UploadError::Cancelled);
  uploader.cancel(now);  // not busy: nothing more
  EXPECT_TRUE(out().empty());
}

TEST_F(MissionUploaderTest, LinkLostFailsWithoutSending) {
  startFour();
  uploader.linkLost(now);
  EXPECT_TRUE(out().empty());
  EXPECT_EQ(uploader.status().error, UploadError::LinkLost);
  EXPECT_EQ(describe(uploader.status()), "link lost");
}

TEST_F(MissionUploaderTest, AnEmptyMissionSendsCountZeroAndWaitsForTheAck) {
  uploader.start({}, now);
  EXPECT_EQ(single<MissionCount>(out()).count, 0);
  at(1500);
  EXPECT_EQ(single<MissionCount>(out()).count, 0);
  fromVehicle(ackOf(MAV_MISSION_ACCEPTED));
  EXPECT_EQ(uploader.status().state, UploadState::Accepted);
  EXPECT_EQ(uploader.status().total, 0);
}

TEST_F(MissionUploaderTest, ANewStartAbandonsTheUploadInProgress) {
  startFour();
  fromVehicle(requestFor(2));
  out();
  auto shorter = straightMission(2);
  shorter[1].x = 777;
  uploader.start(shorter, now);
  EXPECT_EQ(single<MissionCount>(out()).count, 2);
  EXPECT_EQ(uploader.status().acknowledged, 0);
  fromVehicle(requestFor(1));
  EXPECT_EQ(single<MissionItemInt>(out()).x, 777);
}

TEST(MissionUploader, RefusesMoreThan65535Items) {
  MissionUploader uploader;
  EXPECT_THROW(uploader.start(std::vector<MissionItemInt>(65536), 0), InputError);
  EXPECT_FALSE(uploader.busy());
}

TEST(MissionUploader, TimeoutsFollowTheOptions) {
  UploadOptions options;
  options.handshakeTimeout = 100;
  options.itemTimeout = 20;
  options.maxRetries = 1;
  MissionUploader uploader(options);
  uploader.start(straightMission(2), 0);
  uploader.tick(100);
  uploader.tick(200);
  EXPECT_EQ(uploader.status().error, UploadError::HandshakeTimeout);
  uploader.start(straightMission(2), 1000);
  uploader.handle(requestFor(0), 1, 1, 1000);
  uploader.tick(1019);
  EXPECT_TRUE(uploader.busy());
  uploader.tick(1020);
  EXPECT_EQ(uploader.status().error, UploadError::ItemTimeout);
  EXPECT_EQ(uploader.status().failedItem, 0);
}

}  // namespace
}  // namespace bd::mav
