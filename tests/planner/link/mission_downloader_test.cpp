// SPDX-License-Identifier: MIT
#include "planner/link/mission_downloader.h"

#include <gtest/gtest.h>

#include "planner/link/mission_receiver.h"
#include "planner/link/mission_uploader.h"
#include "tests/support/message_helpers.h"

namespace bd::mav {
namespace {

using testing::ackOf;
using testing::single;
using testing::straightMission;

MissionCount countForGcs(int n) {
  MissionCount c;
  c.targetSystem = 255;
  c.targetComponent = 190;
  c.count = static_cast<std::uint16_t>(n);
  return c;
}

MissionItemInt itemForGcs(const MissionItemInt& item) {
  MissionItemInt copy = item;
  copy.targetSystem = 255;
  copy.targetComponent = 190;
  return copy;
}

class MissionDownloaderTest : public ::testing::Test {
 protected:
  void fromVehicle(const Message& m) { downloader.handle(m, 1, 1, now); }
  void at(Millis t) {
    now = t;
    downloader.tick(now);
  }
  std::vector<Message> out() { return downloader.takeOutbox(); }

  Millis now = 0;
  MissionDownloader downloader;
  const std::vector<MissionItemInt> mission = straightMission(3);
};

TEST_F(MissionDownloaderTest, RequestsTheListThenEveryItemAndAcksTheEnd) {
  downloader.start(now);
  const auto list = single<MissionRequestList>(out());
  EXPECT_EQ(list.targetSystem, 1);
  EXPECT_EQ(list.missionType, MAV_MISSION_TYPE_MISSION);
  fromVehicle(countForGcs(3));
  for (int k = 0; k < 3; ++k) {
    const auto request = single<MissionRequestInt>(out());
    EXPECT_EQ(request.seq, k);
    EXPECT_EQ(request.targetSystem, 1);
    fromVehicle(itemForGcs(mission[k]));
  }
  EXPECT_EQ(single<MissionAck>(out()).type, MAV_MISSION_ACCEPTED);
  EXPECT_EQ(downloader.status().state, DownloadState::Accepted);
  ASSERT_EQ(downloader.items().size(), 3u);
  for (int k = 0; k < 3; ++k)
    EXPECT_EQ(downloader.items()[k].x, mission[k].x);
  EXPECT_EQ(describe(downloader.status()), "read back 3 items");
}

TEST_F(MissionDownloaderTest, HandshakeTimeoutResendsTheListThenFails) {
  downloader.start(now);
  out();
  for (int retry = 1; retry <= 5; ++retry) {
    at(retry * 1500 - 1);
    EXPECT_TRUE(out().empty());
    at(retry * 1500);
    single<MissionRequestList>(out());
  }
  at(9000);
  EXPECT_EQ(downloader.status().error, DownloadError::HandshakeTimeout);
  EXPECT_TRUE(out().empty());
}

TEST_F(MissionDownloaderTest, ItemTimeoutRequestsAgainThenFailsAtThatItem) {
  downloader.start(now);
  fromVehicle(countForGcs(3));
  fromVehicle(itemForGcs(mission[0]));
  out();
  const DownloadOptions defaults;
  for (int retry = 1; retry <= defaults.maxRetries; ++retry) {
    at(retry * defaults.itemTimeout - 1);
    EXPECT_TRUE(out().empty());
    at(retry * defaults.itemTimeout);
    ASSERT_EQ(single<MissionRequestInt>(out()).seq, 1);
  }
  at((defaults.maxRetries + 1) * defaults.itemTimeout);
  EXPECT_EQ(downloader.status().error, DownloadError::ItemTimeout);
  EXPECT_EQ(downloader.status().failedItem, 1);
  EXPECT_EQ(describe(downloader.status()), "timeout at item 1 of 3");
}

TEST_F(MissionDownloaderTest, AStaleItemRestartsTheRetryCount) {
  MissionDownloader quick(DownloadOptions{.itemTimeout = 40, .maxRetries = 2});
  quick.start(0);
  quick.handle(countForGcs(3), 1, 1, 0);
  quick.tick(40);
  quick.tick(80);
  quick.handle(itemForGcs(mission[2]), 1, 1, 90);  // not the one asked for, but the vehicle lives
  quick.tick(120);
  quick.tick(160);
  EXPECT_TRUE(quick.busy());
  quick.tick(200);
  EXPECT_EQ(quick.status().error, DownloadError::ItemTimeout);
  EXPECT_EQ(quick.status().failedItem, 0);
}

TEST_F(MissionDownloaderTest, StaleItemsAndASecondCountAreIgnored) {
  downloader.start(now);
  fromVehicle(countForGcs(3));
  fromVehicle(itemForGcs(mission[0]));
  out();
  fromVehicle(countForGcs(3));          // answer to a resent REQUEST_LIST
  fromVehicle(itemForGcs(mission[0]));  // duplicate
  fromVehicle(itemForGcs(mission[2]));  // not the one asked for
  EXPECT_TRUE(out().empty());
  EXPECT_EQ(downloader.status().received, 1);
  downloader.handle(itemForGcs(mission[1]), 2, 1, now);  // another vehicle
  EXPECT_EQ(downloader.status().received, 1);
}

TEST_F(MissionDownloaderTest, AnEmptyMissionIsAckedAtOnce) {
  downloader.start(now);
  out();
  fromVehicle(countForGcs(0));
  EXPECT_EQ(single<MissionAck>(out()).type, MAV_MISSION_ACCEPTED);
  EXPECT_EQ(downloader.status().state, DownloadState::Accepted);
  EXPECT_TRUE(downloader.items().empty());
}

TEST_F(MissionDownloaderTest, AnErrorAckFromTheVehicleFails) {
  downloader.start(now);
  fromVehicle(ackOf(MAV_MISSION_DENIED));
  EXPECT_EQ(downloader.status().error, DownloadError::Rejected);
  EXPECT_EQ(describe(downloader.status()), "refused by the vehicle: MAV_MISSION_DENIED (14)");
}

TEST_F(MissionDownloaderTest, CancelAcksOnlyOnceItemsWereRequested) {
  downloader.start(now);
  out();
  downloader.cancel(now);
  EXPECT_TRUE(out().empty());
  downloader.start(now);
  fromVehicle(countForGcs(3));
  out();
  downloader.cancel(now);
  EXPECT_EQ(single<MissionAck>(out()).type, MAV_MISSION_OPERATION_CANCELLED);
  EXPECT_EQ(downloader.status().error, DownloadError::Cancelled);
}

// The three machines talk to each other directly (no bytes, no faults): what goes up comes back.
TEST(MissionRoundTrip, UploadThenDownloadReturnsTheSameItems) {
  MissionUploader uploader;
  MissionDownloader downloader;
  MissionReceiver vehicle(1, 1);
  const auto items = straightMission(40);
  Millis now = 0;
  auto pump = [&] {
    for (int round = 0; round < 1000; ++round) {
      bool moved = false;
      for (const auto& m : uploader.takeOutbox())
        vehicle.handle(m, 255, 190, now), moved = true;
      for (const auto& m : downloader.takeOutbox())
        vehicle.handle(m, 255, 190, now), moved = true;
      for (const auto& m : vehicle.takeOutbox()) {
        uploader.handle(m, 1, 1, now);
        downloader.handle(m, 1, 1, now);
        moved = true;
      }
      if (!moved)
        return;
    }
  };
  uploader.start(items, now);
  pump();
  ASSERT_EQ(uploader.status().state, UploadState::Accepted);
  downloader.start(now);
  pump();
  ASSERT_EQ(downloader.status().state, DownloadState::Accepted);
  ASSERT_EQ(downloader.items().size(), items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    MissionItemInt expected = items[i];
    expected.targetSystem = 255;
    expected.targetComponent = 190;
    EXPECT_EQ(downloader.items()[i], expected) << i;
  }
  EXPECT_FALSE(vehicle.serving());
}

}  // namespace
}  // namespace bd::mav
