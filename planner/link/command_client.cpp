// SPDX-License-Identifier: MIT
#include "planner/link/command_client.h"

#include <algorithm>
#include <utility>

#include "planner/link/mission_result_names.h"

namespace bd::mav {
namespace {

// What a refusal means, for a user.
const char* refusalInWords(std::uint8_t result) {
  switch (result) {
    case MAV_RESULT_TEMPORARILY_REJECTED:
      return "temporarily rejected by the vehicle (try again)";
    case MAV_RESULT_DENIED:
      return "denied by the vehicle";
    case MAV_RESULT_UNSUPPORTED:
      return "not supported by the vehicle";
    case MAV_RESULT_FAILED:
      return "failed on the vehicle";
    case MAV_RESULT_CANCELLED:
      return "cancelled by the vehicle";
    default:
      return "refused by the vehicle";
  }
}

}  // namespace

std::string describe(const CommandStatus& s) {
  const std::string name = commandName(s.command);
  switch (s.state) {
    case CommandState::Idle:
      return name + ": not sent";
    case CommandState::InProgress:
      return name + ": waiting for the vehicle (attempt " + std::to_string(s.attempts) + ")";
    case CommandState::Done:
      return name + " accepted";
    case CommandState::Failed:
      break;
  }
  switch (s.error) {
    case CommandError::Timeout:
      return name + ": no answer from the vehicle after " + std::to_string(s.attempts) +
             " attempts";
    case CommandError::Rejected:
      return name + " " + refusalInWords(s.result) + ": " + commandResultName(s.result);
    case CommandError::Superseded:
      return name + ": replaced by a newer command of the same kind";
    case CommandError::LinkLost:
      return name + ": link lost";
    case CommandError::None:
      break;
  }
  return name + ": failed";
}

CommandClient::CommandClient(CommandOptions options) : m_options(options) {}

void CommandClient::send(CommandLong command, Millis now) {
  for (std::size_t i = 0; i < m_inFlight.size(); ++i) {
    if (m_inFlight[i].message.command == command.command) {
      finish(i, CommandState::Failed, CommandError::Superseded);
      break;
    }
  }
  command.targetSystem = m_options.targetSystem;
  command.targetComponent = m_options.targetComponent;
  InFlight entry;
  entry.message = command;
  entry.status.state = CommandState::InProgress;
  entry.status.command = command.command;
  transmit(entry, now);
  m_inFlight.push_back(entry);
}

void CommandClient::handle(const Message& message, std::uint8_t fromSystem, std::uint8_t,
                           Millis now) {
  const auto* ack = std::get_if<CommandAck>(&message);
  if (!ack || fromSystem != m_options.targetSystem)
    return;
  if (ack->targetSystem != 0 && ack->targetSystem != m_options.ownSystem)
    return;
  const auto it = std::find_if(m_inFlight.begin(), m_inFlight.end(), [&](const InFlight& e) {
    return e.message.command == ack->command;
  });
  if (it == m_inFlight.end())
    return;
  if (ack->result == MAV_RESULT_IN_PROGRESS) {
    // The vehicle is working on it: resending would start it again.
    it->inProgress = true;
    it->status.progress = ack->progress;
    it->deadline = now + m_options.inProgressTimeout;
    return;
  }
  it->status.result = ack->result;
  const bool accepted = ack->result == MAV_RESULT_ACCEPTED;
  finish(static_cast<std::size_t>(it - m_inFlight.begin()),
         accepted ? CommandState::Done : CommandState::Failed,
         accepted ? CommandError::None : CommandError::Rejected);
}

void CommandClient::tick(Millis now) {
  for (std::size_t i = 0; i < m_inFlight.size();) {
    InFlight& entry = m_inFlight[i];
    if (now < entry.deadline) {
      ++i;
    } else if (!entry.inProgress && entry.status.attempts <= m_options.maxRetries) {
      transmit(entry, now);
      ++i;
    } else {
      finish(i, CommandState::Failed, CommandError::Timeout);
    }
  }
}

void CommandClient::linkLost(Millis) {
  while (!m_inFlight.empty())
    finish(0, CommandState::Failed, CommandError::LinkLost);
}

std::vector<Message> CommandClient::takeOutbox() {
  return std::exchange(m_outbox, {});
}

std::vector<CommandStatus> CommandClient::takeFinished() {
  return std::exchange(m_finished, {});
}

const CommandStatus* CommandClient::pending(std::uint16_t command) const {
  for (const InFlight& entry : m_inFlight)
    if (entry.message.command == command)
      return &entry.status;
  return nullptr;
}

void CommandClient::transmit(InFlight& entry, Millis now) {
  // confirmation: 0 on the first transmission, +1 on every resend (the command protocol).
  entry.message.confirmation = static_cast<std::uint8_t>(entry.status.attempts);
  m_outbox.emplace_back(entry.message);
  ++entry.status.attempts;
  entry.deadline = now + m_options.timeout;
}

void CommandClient::finish(std::size_t index, CommandState state, CommandError error) {
  CommandStatus status = m_inFlight[index].status;
  status.state = state;
  status.error = error;
  m_finished.push_back(status);
  m_inFlight.erase(m_inFlight.begin() + static_cast<std::ptrdiff_t>(index));
}

}  // namespace bd::mav
