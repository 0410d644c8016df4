// SPDX-License-Identifier: MIT
// COMMAND_LONG with retries (https://mavlink.io/en/services/command.html): resent after a timeout
// with confirmation + 1, done on the COMMAND_ACK for that command; MAV_RESULT_IN_PROGRESS stops the
// resends and keeps waiting. Several different commands may be in flight; sending a command whose
// id is already in flight replaces it (pause then continue: the latest wins).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "planner/link/link_clock.h"
#include "planner/link/messages.h"

namespace bd::mav {

struct CommandOptions {
  Millis timeout = 1000;  // COMMAND_LONG -> COMMAND_ACK
  int maxRetries = 3;
  Millis inProgressTimeout = 10000;  // after an IN_PROGRESS ack: wait this long for the final one
  std::uint8_t targetSystem = 1, targetComponent = 1;
  std::uint8_t ownSystem = 255, ownComponent = 190;
};

enum class CommandState { Idle, InProgress, Done, Failed };
enum class CommandError { None, Timeout, Rejected, Superseded, LinkLost };

struct CommandStatus {
  CommandState state = CommandState::Idle;
  CommandError error = CommandError::None;
  std::uint16_t command = 0;
  std::uint8_t result = MAV_RESULT_ACCEPTED;  // the vehicle's MAV_RESULT (Done or Rejected)
  std::uint8_t progress = 0;                  // from the last IN_PROGRESS ack
  int attempts = 0;                           // COMMAND_LONGs sent
};

// "MAV_CMD_MISSION_START (300) accepted", "MAV_CMD_DO_PAUSE_CONTINUE (193) denied by the vehicle:
// MAV_RESULT_DENIED (2)", "MAV_CMD_MISSION_START (300): no answer after 4 attempts", ...
std::string describe(const CommandStatus& status);

class CommandClient {
 public:
  explicit CommandClient(CommandOptions options = {});

  // target system/component are taken from the options; confirmation starts at 0.
  void send(CommandLong command, Millis now);
  void handle(const Message& message, std::uint8_t fromSystem, std::uint8_t fromComponent,
              Millis now);
  void tick(Millis now);
  void linkLost(Millis now);  // every command in flight fails with LinkLost

  std::vector<Message> takeOutbox();
  std::vector<CommandStatus> takeFinished();  // commands done or failed since the last call
  bool busy() const { return !m_inFlight.empty(); }
  // The status of the command in flight with this id, nullptr when none.
  const CommandStatus* pending(std::uint16_t command) const;

 private:
  struct InFlight {
    CommandLong message;
    CommandStatus status;
    Millis deadline = 0;
    bool inProgress = false;  // an IN_PROGRESS ack came: no more resends
  };
  void transmit(InFlight& entry, Millis now);
  void finish(std::size_t index, CommandState state, CommandError error);

  CommandOptions m_options;
  std::vector<InFlight> m_inFlight;
  std::vector<CommandStatus> m_finished;
  std::vector<Message> m_outbox;
};

}  // namespace bd::mav
