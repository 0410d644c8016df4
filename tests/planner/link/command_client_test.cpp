// SPDX-License-Identifier: MIT
#include "planner/link/command_client.h"

#include <gtest/gtest.h>

#include "tests/support/message_helpers.h"

namespace bd::mav {
namespace {

using testing::single;

CommandLong startCommand() {
  CommandLong c;
  c.command = MAV_CMD_MISSION_START;
  c.confirmation = 9;  // the client sets it
  return c;
}

CommandAck ackOf(std::uint16_t command, std::uint8_t result) {
  CommandAck a;
  a.command = command;
  a.result = result;
  a.targetSystem = 255;
  a.targetComponent = 190;
  return a;
}

class CommandClientTest : public ::testing::Test {
 protected:
  void fromVehicle(const Message& m) { client.handle(m, 1, 1, now); }
  void at(Millis t) {
    now = t;
    client.tick(now);
  }
  std::vector<Message> out() { return client.takeOutbox(); }

  Millis now = 0;
  CommandClient client;
};

TEST_F(CommandClientTest, SendsToTheVehicleAndIsDoneOnItsAck) {
  client.send(startCommand(), now);
  const auto sent = single<CommandLong>(out());
  EXPECT_EQ(sent.command, MAV_CMD_MISSION_START);
  EXPECT_EQ(sent.confirmation, 0);
  EXPECT_EQ(sent.targetSystem, 1);
  EXPECT_EQ(sent.targetComponent, 1);
  EXPECT_TRUE(client.busy());
  ASSERT_NE(client.pending(MAV_CMD_MISSION_START), nullptr);
  fromVehicle(ackOf(MAV_CMD_MISSION_START, MAV_RESULT_ACCEPTED));
  EXPECT_FALSE(client.busy());
  const auto finished = client.takeFinished();
  ASSERT_EQ(finished.size(), 1u);
  EXPECT_EQ(finished[0].state, CommandState::Done);
  EXPECT_EQ(finished[0].attempts, 1);
  EXPECT_EQ(describe(finished[0]), "MAV_CMD_MISSION_START (300) accepted");
  EXPECT_TRUE(client.takeFinished().empty());
}

TEST_F(CommandClientTest, ResendsWithTheConfirmationCountedUpThenTimesOut) {
  client.send(startCommand(), now);
  out();
  for (int retry = 1; retry <= 3; ++retry) {
    at(retry * 1000 - 1);
    EXPECT_TRUE(out().empty());
    at(retry * 1000);
    EXPECT_EQ(single<CommandLong>(out()).confirmation, retry);
  }
  at(3999);
  EXPECT_TRUE(client.busy());
  at(4000);
  EXPECT_FALSE(client.busy());
  EXPECT_TRUE(out().empty());
  const auto finished = client.takeFinished();
  ASSERT_EQ(finished.size(), 1u);
  EXPECT_EQ(finished[0].error, CommandError::Timeout);
  EXPECT_EQ(finished[0].attempts, 4);
  EXPECT_EQ(describe(finished[0]),
            "MAV_CMD_MISSION_START (300): no answer from the vehicle after 4 attempts");
}

TEST_F(CommandClientTest, ARefusalIsReportedInWords) {
  client.send(startCommand(), now);
  fromVehicle(ackOf(MAV_CMD_MISSION_START, MAV_RESULT_DENIED));
  const auto finished = client.takeFinished();
  ASSERT_EQ(finished.size(), 1u);
  EXPECT_EQ(finished[0].state, CommandState::Failed);
  EXPECT_EQ(finished[0].error, CommandError::Rejected);
  EXPECT_EQ(finished[0].result, MAV_RESULT_DENIED);
  EXPECT_EQ(describe(finished[0]),
            "MAV_CMD_MISSION_START (300) denied by the vehicle: MAV_RESULT_DENIED (2)");
  CommandStatus temporarily = finished[0];
  temporarily.result = MAV_RESULT_TEMPORARILY_REJECTED;
  EXPECT_NE(describe(temporarily).find("try again"), std::string::npos);
}

TEST_F(CommandClientTest, InProgressStopsTheResendsAndWaitsForTheFinalAck) {
  client.send(startCommand(), now);
  out();
  at(500);
  auto progress = ackOf(MAV_CMD_MISSION_START, MAV_RESULT_IN_PROGRESS);
  progress.progress = 40;
  fromVehicle(progress);
  at(5000);
  EXPECT_TRUE(out().empty()) << "no resend while the vehicle works on it";
  ASSERT_NE(client.pending(MAV_CMD_MISSION_START), nullptr);
  EXPECT_EQ(client.pending(MAV_CMD_MISSION_START)->progress, 40);
  fromVehicle(ackOf(MAV_CMD_MISSION_START, MAV_RESULT_ACCEPTED));
  EXPECT_EQ(client.takeFinished().at(0).state, CommandState::Done);
}

TEST_F(CommandClientTest, InProgressWithoutAFinalAckTimesOut) {
  client.send(startCommand(), now);
  fromVehicle(ackOf(MAV_CMD_MISSION_START, MAV_RESULT_IN_PROGRESS));
  at(9999);
  EXPECT_TRUE(client.busy());
  at(10000);
  EXPECT_EQ(client.takeFinished().at(0).error, CommandError::Timeout);
}

TEST_F(CommandClientTest, AcksForOtherCommandsSystemsOrStationsAreIgnored) {
  client.send(startCommand(), now);
  fromVehicle(ackOf(MAV_CMD_DO_PAUSE_CONTINUE, MAV_RESULT_ACCEPTED));
  client.handle(ackOf(MAV_CMD_MISSION_START, MAV_RESULT_ACCEPTED), 2, 1, now);
  auto forOther = ackOf(MAV_CMD_MISSION_START, MAV_RESULT_ACCEPTED);
  forOther.targetSystem = 254;
  fromVehicle(forOther);
  EXPECT_TRUE(client.busy());
  EXPECT_TRUE(client.takeFinished().empty());
  auto untargeted = ackOf(MAV_CMD_MISSION_START, MAV_RESULT_ACCEPTED);
  untargeted.targetSystem = 0;  // an old sender leaves the extension out
  fromVehicle(untargeted);
  EXPECT_FALSE(client.busy());
}

TEST_F(CommandClientTest, TheSameCommandAgainReplacesTheOneInFlight) {
  CommandLong pause;
  pause.command = MAV_CMD_DO_PAUSE_CONTINUE;
  pause.param1 = 0;
  client.send(pause, now);
  at(1000);  // one resend
  CommandLong resume = pause;
  resume.param1 = 1;
  client.send(resume, now);
  const auto sent = testing::allOf<CommandLong>(out());
  ASSERT_EQ(sent.size(), 3u);
  EXPECT_EQ(sent.back().param1, 1.0f);
  EXPECT_EQ(sent.back().confirmation, 0);
  const auto finished = client.takeFinished();
  ASSERT_EQ(finished.size(), 1u);
  EXPECT_EQ(finished[0].error, CommandError::Superseded);
  at(2000);
  EXPECT_EQ(single<CommandLong>(out()).param1, 1.0f);
}

TEST_F(CommandClientTest, DifferentCommandsAreInFlightTogether) {
  client.send(startCommand(), now);
  CommandLong stop;
  stop.command = MAV_CMD_COMPONENT_ARM_DISARM;
  stop.param2 = kForceDisarmMagic;
  client.send(stop, now);
  EXPECT_EQ(out().size(), 2u);
  fromVehicle(ackOf(MAV_CMD_COMPONENT_ARM_DISARM, MAV_RESULT_ACCEPTED));
  EXPECT_NE(client.pending(MAV_CMD_MISSION_START), nullptr);
  EXPECT_EQ(client.pending(MAV_CMD_COMPONENT_ARM_DISARM), nullptr);
  at(1000);
  EXPECT_EQ(single<CommandLong>(out()).command, MAV_CMD_MISSION_START);
}

TEST_F(CommandClientTest, LinkLostFailsEveryCommandInFlight) {
  client.send(startCommand(), now);
  CommandLong pause;
  pause.command = MAV_CMD_DO_PAUSE_CONTINUE;
  client.send(pause, now);
  client.linkLost(now);
  EXPECT_FALSE(client.busy());
  const auto finished = client.takeFinished();
  ASSERT_EQ(finished.size(), 2u);
  for (const auto& f : finished)
    EXPECT_EQ(f.error, CommandError::LinkLost);
  EXPECT_EQ(describe(finished[1]), "MAV_CMD_DO_PAUSE_CONTINUE (193): link lost");
}

TEST(CommandClient, TimeoutAndRetriesFollowTheOptions) {
  CommandOptions options;
  options.timeout = 50;
  options.maxRetries = 0;
  CommandClient client(options);
  client.send(startCommand(), 0);
  client.tick(50);
  EXPECT_EQ(client.takeOutbox().size(), 1u);
  EXPECT_EQ(client.takeFinished().at(0).attempts, 1);
}

}  // namespace
}  // namespace bd::mav
