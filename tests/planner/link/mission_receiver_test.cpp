// SPDX-License-Identifier: MIT
#include "planner/link/mission_receiver.h"

#include <gtest/gtest.h>

#include "tests/support/message_helpers.h"

namespace bd::mav {
namespace {

using testing::ackOf;
using testing::allOf;
using testing::single;
using testing::straightMission;

constexpr std::uint8_t kGcs = 255, kPlanner = 190;

MissionRequestInt requestToVehicle(int seq) {
  MissionRequestInt r;
  r.targetSystem = 1;
  r.targetComponent = 1;
  r.seq = static_cast<std::uint16_t>(seq);
  return r;
}

// A mission of n items none of which equals an item of straightMission.
std::vector<MissionItemInt> otherMission(int n) {
  auto items = straightMission(n);
  for (auto& item : items)
    item.y += 1;
  return items;
}

MissionCount countOf(int n) {
  MissionCount c;
  c.targetSystem = 1;
  c.targetComponent = 1;
  c.count = static_cast<std::uint16_t>(n);
  return c;
}

class MissionReceiverTest : public ::testing::Test {
 protected:
  void fromGcs(const Message& m) { receiver.handle(m, kGcs, kPlanner, now); }
  void at(Millis t) {
    now = t;
    receiver.tick(now);
  }
  std::vector<Message> out() { return receiver.takeOutbox(); }
  // Uploads `items` without faults and returns the ACK's result.
  std::uint8_t upload(const std::vector<MissionItemInt>& items) {
    fromGcs(countOf(static_cast<int>(items.size())));
    for (const auto& item : items) {
      out();
      fromGcs(item);
    }
    return single<MissionAck>(out()).type;
  }

  Millis now = 0;
  MissionReceiver receiver{1, 1, ReceiverOptions{}};
  const std::vector<MissionItemInt> previous = straightMission(3);
  const std::vector<MissionItemInt> next = otherMission(5);
};

TEST_F(MissionReceiverTest, ReceivesInOrderAndSwapsInOnlyWhenComplete) {
  ASSERT_EQ(upload(previous), MAV_MISSION_ACCEPTED);
  EXPECT_EQ(receiver.acceptedCount(), 1u);
  fromGcs(countOf(5));
  EXPECT_TRUE(receiver.receiving());
  for (int k = 0; k < 5; ++k) {
    const auto request = single<MissionRequestInt>(out());
    EXPECT_EQ(request.seq, k);
    EXPECT_EQ(request.targetSystem, kGcs);
    EXPECT_EQ(request.targetComponent, kPlanner);
    EXPECT_EQ(receiver.mission(), previous) << "the old mission holds until the new one is whole";
    fromGcs(next[k]);
  }
  const auto ack = single<MissionAck>(out());
  EXPECT_EQ(ack.type, MAV_MISSION_ACCEPTED);
  EXPECT_EQ(ack.targetSystem, kGcs);
  EXPECT_EQ(receiver.mission(), next);
  EXPECT_EQ(receiver.acceptedCount(), 2u);
  EXPECT_FALSE(receiver.receiving());
}

TEST_F(MissionReceiverTest, ALostItemIsRequestedAgainUntilTheUploaderIsSilentTooLong) {
  upload(previous);
  fromGcs(countOf(5));
  fromGcs(next[0]);
  EXPECT_EQ(allOf<MissionRequestInt>(out()).back().seq, 1);
  const ReceiverOptions defaults;
  const Millis period = defaults.itemTimeout;
  for (int retry = 1; retry <= defaults.maxRetries; ++retry) {
    at(retry * period - 1);
    EXPECT_TRUE(out().empty());
    at(retry * period);
    ASSERT_EQ(single<MissionRequestInt>(out()).seq, 1) << retry;
  }
  at((defaults.maxRetries + 1) * period);
  EXPECT_EQ(single<MissionAck>(out()).type, MAV_MISSION_OPERATION_CANCELLED);
  EXPECT_FALSE(receiver.receiving());
  EXPECT_EQ(receiver.mission(), previous);
  fromGcs(next[1]);  // too late: not receiving any more
  EXPECT_TRUE(out().empty());
  EXPECT_EQ(receiver.mission(), previous);
}

TEST_F(MissionReceiverTest, TheTimingFollowsTheOptions) {
  MissionReceiver quick(1, 1, ReceiverOptions{.itemTimeout = 40, .maxRetries = 2});
  quick.handle(countOf(2), kGcs, kPlanner, 0);
  quick.takeOutbox();
  quick.tick(40);
  quick.tick(80);
  EXPECT_EQ(quick.takeOutbox().size(), 2u);
  EXPECT_TRUE(quick.receiving());
  quick.tick(120);
  EXPECT_EQ(single<MissionAck>(quick.takeOutbox()).type, MAV_MISSION_OPERATION_CANCELLED);
}

TEST_F(MissionReceiverTest, AnyWordFromTheUploaderRestartsTheRetryCount) {
  MissionReceiver quick(1, 1, ReceiverOptions{.itemTimeout = 40, .maxRetries = 2});
  quick.handle(countOf(3), kGcs, kPlanner, 0);
  quick.handle(next[0], kGcs, kPlanner, 0);
  quick.tick(40);
  quick.tick(80);
  quick.handle(next[0], kGcs, kPlanner, 90);  // a resend of the item before: the uploader lives
  quick.tick(120);
  quick.tick(160);
  EXPECT_TRUE(quick.receiving());
  quick.tick(200);
  EXPECT_FALSE(quick.receiving());
}

TEST_F(MissionReceiverTest, AnItemInAnotherFrameIsRefused) {
  upload(previous);
  fromGcs(countOf(5));
  fromGcs(next[0]);
  auto enu = next[1];
  enu.frame = MAV_FRAME_LOCAL_ENU;
  out();
  fromGcs(enu);
  EXPECT_EQ(single<MissionAck>(out()).type, MAV_MISSION_UNSUPPORTED_FRAME);
  EXPECT_FALSE(receiver.receiving());
  EXPECT_EQ(receiver.mission(), previous);
  fromGcs(next[2]);
  EXPECT_TRUE(out().empty());
}

TEST_F(MissionReceiverTest, ACommandOtherThanAWaypointIsRefused) {
  upload(previous);
  fromGcs(countOf(5));
  auto start = next[0];
  start.command = MAV_CMD_MISSION_START;
  out();
  fromGcs(start);
  EXPECT_EQ(single<MissionAck>(out()).type, MAV_MISSION_UNSUPPORTED);
  EXPECT_EQ(receiver.mission(), previous);
}

TEST_F(MissionReceiverTest, ANewCountWhileReceivingRestarts) {
  fromGcs(countOf(5));
  fromGcs(next[0]);
  fromGcs(next[1]);
  out();
  fromGcs(countOf(3));
  EXPECT_EQ(single<MissionRequestInt>(out()).seq, 0);
  for (const auto& item : previous)
    fromGcs(item);
  EXPECT_EQ(allOf<MissionAck>(out()).back().type, MAV_MISSION_ACCEPTED);
  EXPECT_EQ(receiver.mission(), previous);
}

TEST_F(MissionReceiverTest, OutOfSequenceItemsAreDroppedAndTheExpectedOneRequestedAgain) {
  fromGcs(countOf(5));
  fromGcs(next[0]);
  fromGcs(next[1]);  // all at t = 0: item 2 requested at 0, the timer due at 125
  out();
  now = 70;
  fromGcs(next[1]);  // a duplicate
  EXPECT_EQ(single<MissionRequestInt>(out()).seq, 2);
  now = 80;
  fromGcs(next[0]);  // stale, but we asked 10 ms ago: no echo
  EXPECT_TRUE(out().empty());
  now = 140;
  fromGcs(next[3]);  // ahead of the request
  EXPECT_EQ(receiver.expectedItem(), 2);
  // The re-requests left the timer on its beat: due at 125, then 250.
  out();  // the request for the item ahead
  at(124);
  EXPECT_TRUE(out().empty());
  at(125);
  EXPECT_EQ(single<MissionRequestInt>(out()).seq, 2);
  at(249);
  EXPECT_TRUE(out().empty());
  at(250);
  EXPECT_EQ(single<MissionRequestInt>(out()).seq, 2);
  for (int k = 2; k < 5; ++k)
    fromGcs(next[k]);
  EXPECT_EQ(allOf<MissionAck>(out()).back().type, MAV_MISSION_ACCEPTED);
  EXPECT_EQ(receiver.mission(), next);
}

TEST_F(MissionReceiverTest, TheFinalAckIsRepeatedUnasked) {
  upload(next);
  const ReceiverOptions defaults;
  for (int k = 1; k <= defaults.finalAckRepeats; ++k) {
    at(k * defaults.itemTimeout - 1);
    EXPECT_TRUE(out().empty());
    at(k * defaults.itemTimeout);
    const auto ack = single<MissionAck>(out());
    EXPECT_EQ(ack.type, MAV_MISSION_ACCEPTED);
    EXPECT_EQ(ack.targetSystem, kGcs);
  }
  at(100 * defaults.itemTimeout);
  EXPECT_TRUE(out().empty());
  EXPECT_EQ(receiver.acceptedCount(), 1u);
}

TEST_F(MissionReceiverTest, ANewUploadStopsTheFinalAckRepeats) {
  upload(next);
  fromGcs(countOf(2));
  out();
  at(ReceiverOptions{}.itemTimeout);
  EXPECT_EQ(single<MissionRequestInt>(out()).seq, 0);  // the new upload's retry, no old ACK
}

TEST_F(MissionReceiverTest, ItemsFromAnotherStationDoNotJoinTheUpload) {
  fromGcs(countOf(2));
  out();
  receiver.handle(next[0], 254, kPlanner, now);
  EXPECT_TRUE(out().empty());
  EXPECT_EQ(receiver.expectedItem(), 0);
}

TEST_F(MissionReceiverTest, TheUploadersCancelAbortsAndKeepsThePreviousMission) {
  upload(previous);
  fromGcs(countOf(5));
  fromGcs(next[0]);
  out();
  fromGcs(ackOf(MAV_MISSION_OPERATION_CANCELLED, 1, 1));
  EXPECT_FALSE(receiver.receiving());
  EXPECT_TRUE(out().empty());
  at(10000);
  EXPECT_TRUE(out().empty()) << "no more requests after a cancel";
  EXPECT_EQ(receiver.mission(), previous);
}

TEST_F(MissionReceiverTest, TooManyItemsForTheCapacityGetNoSpace) {
  MissionReceiver small(1, 1, ReceiverOptions{.capacity = 4});
  small.handle(countOf(3), kGcs, kPlanner, 0);
  for (const auto& item : previous)
    small.handle(item, kGcs, kPlanner, 0);
  small.takeOutbox();
  small.handle(countOf(5), kGcs, kPlanner, 0);
  const std::vector<Message> answer = small.takeOutbox();
  ASSERT_EQ(answer.size(), 2u);  // the ACK, and the capacity in words (as ArduPilot says it)
  EXPECT_EQ(std::get<MissionAck>(answer[0]).type, MAV_MISSION_NO_SPACE);
  EXPECT_EQ(std::get<StatusText>(answer[1]).text, "Only 4 items are supported");
  EXPECT_FALSE(small.receiving());
  EXPECT_EQ(small.mission(), previous);
  EXPECT_EQ(small.acceptedCount(), 1u);
}

TEST_F(MissionReceiverTest, ClearAllEmptiesTheMissionAndAcks) {
  upload(previous);
  MissionClearAll clear;
  clear.targetSystem = 1;
  fromGcs(clear);
  EXPECT_EQ(single<MissionAck>(out()).type, MAV_MISSION_ACCEPTED);
  EXPECT_TRUE(receiver.mission().empty());
  EXPECT_EQ(receiver.acceptedCount(), 2u);
}

TEST_F(MissionReceiverTest, ACountOfZeroClearsToo) {
  upload(previous);
  fromGcs(countOf(0));
  EXPECT_EQ(single<MissionAck>(out()).type, MAV_MISSION_ACCEPTED);
  EXPECT_TRUE(receiver.mission().empty());
  EXPECT_FALSE(receiver.receiving());
}

TEST_F(MissionReceiverTest, AnItemOutsideAnUploadIsIgnored) {
  fromGcs(next[0]);
  fromGcs(next[1]);
  EXPECT_TRUE(out().empty());
  EXPECT_TRUE(receiver.mission().empty());
  EXPECT_EQ(receiver.acceptedCount(), 0u);
}

TEST_F(MissionReceiverTest, TheLastItemResentAfterTheFinalAckGetsTheAckAgain) {
  upload(next);  // the uploader never saw this ACK: it resends item 4
  fromGcs(next[4]);
  EXPECT_EQ(single<MissionAck>(out()).type, MAV_MISSION_ACCEPTED);
  EXPECT_EQ(receiver.acceptedCount(), 1u);
  fromGcs(next[3]);  // not the last item: nothing
  EXPECT_TRUE(out().empty());
  receiver.handle(next[4], 254, kPlanner, now);  // not the uploader: nothing
  EXPECT_TRUE(out().empty());
}

TEST_F(MissionReceiverTest, MessagesForOtherVehiclesAreIgnored) {
  auto count = countOf(2);
  count.targetSystem = 2;
  fromGcs(count);
  EXPECT_TRUE(out().empty());
  count = countOf(2);
  count.targetComponent = 5;
  fromGcs(count);
  EXPECT_TRUE(out().empty());
  EXPECT_FALSE(receiver.receiving());
}

TEST_F(MissionReceiverTest, OtherMissionTypesAreUnsupported) {
  auto fence = countOf(2);
  fence.missionType = 1;  // MAV_MISSION_TYPE_FENCE
  fromGcs(fence);
  const auto ack = single<MissionAck>(out());
  EXPECT_EQ(ack.type, MAV_MISSION_UNSUPPORTED);
  EXPECT_EQ(ack.missionType, 1);
  EXPECT_FALSE(receiver.receiving());
}

class MissionReceiverServingTest : public MissionReceiverTest {
 protected:
  void SetUp() override {
    upload(next);
    MissionRequestList list;
    list.targetSystem = 1;
    fromGcs(list);
  }
};

TEST_F(MissionReceiverServingTest, ServesTheCountThenEachRequestedItem) {
  const auto count = single<MissionCount>(out());
  EXPECT_EQ(count.count, 5);
  EXPECT_EQ(count.targetSystem, kGcs);
  EXPECT_TRUE(receiver.serving());
  for (int k : {0, 1, 1, 3}) {
    fromGcs(requestToVehicle(k));
    const auto item = single<MissionItemInt>(out());
    EXPECT_EQ(item.seq, k);
    EXPECT_EQ(item.x, next[k].x);
    EXPECT_EQ(item.targetSystem, kGcs);
  }
  fromGcs(ackOf(MAV_MISSION_ACCEPTED, 1, 1));
  EXPECT_FALSE(receiver.serving());
  fromGcs(requestToVehicle(0));
  EXPECT_TRUE(out().empty());
}

TEST_F(MissionReceiverServingTest, ARequestPastTheEndEndsTheDownload) {
  out();
  fromGcs(requestToVehicle(5));
  EXPECT_EQ(single<MissionAck>(out()).type, MAV_MISSION_INVALID_SEQUENCE);
  EXPECT_FALSE(receiver.serving());
}

TEST_F(MissionReceiverServingTest, SilenceEndsTheDownload) {
  out();
  at(4000);
  fromGcs(requestToVehicle(0));  // re-arms the timeout
  out();
  at(8999);
  EXPECT_TRUE(receiver.serving());
  at(9000);
  EXPECT_FALSE(receiver.serving());
}

TEST_F(MissionReceiverServingTest, AnUploadDuringADownloadIsStillTaken) {
  out();
  fromGcs(countOf(3));
  EXPECT_FALSE(receiver.serving());
  EXPECT_TRUE(receiver.receiving());
}

TEST_F(MissionReceiverTest, ADownloadDuringAnUploadIsDenied) {
  fromGcs(countOf(3));
  out();
  MissionRequestList list;
  list.targetSystem = 1;
  receiver.handle(list, 254, kPlanner, now);
  EXPECT_EQ(single<MissionAck>(out()).type, MAV_MISSION_DENIED);
  EXPECT_TRUE(receiver.receiving());
}

}  // namespace
}  // namespace bd::mav
