// SPDX-License-Identifier: MIT
// The workstation side of a mission upload (https://mavlink.io/en/services/mission.html):
// MISSION_COUNT, the vehicle requests every item by sequence number, the vehicle's MISSION_ACK ends
// it. Bytes and time come from outside: feed handle() with decoded messages and tick() with the
// clock, send what takeOutbox() returns.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "planner/link/link_clock.h"
#include "planner/link/messages.h"

namespace bd::mav {

struct UploadOptions {
  Millis handshakeTimeout = 1500;  // MISSION_COUNT -> first request
  Millis itemTimeout = 250;        // item sent -> next request (or the final ACK)
  int maxRetries = 5;              // resends of one message before the upload fails
  std::uint8_t targetSystem = 1, targetComponent = 1;  // the vehicle
  std::uint8_t ownSystem = 255, ownComponent = 190;    // messages addressed elsewhere are ignored
};

enum class UploadState { Idle, InProgress, Accepted, Failed };
enum class UploadError {
  None,
  HandshakeTimeout,  // no request for the first item after all MISSION_COUNT retries
  ItemTimeout,       // no request for the next item (or final ACK) after all resends of failedItem
  Rejected,          // the vehicle's MISSION_ACK carried an error (result)
  Cancelled,         // cancel() was called
  LinkLost,          // linkLost() was called
  InvalidRequest,    // the vehicle requested an item past the end (failedItem = the seq requested)
};

struct UploadStatus {
  UploadState state = UploadState::Idle;
  UploadError error = UploadError::None;
  int acknowledged = 0;  // items the vehicle has confirmed (a request for k confirms 0..k-1)
  int total = 0;
  int failedItem = -1;  // ItemTimeout / InvalidRequest: the item at fault; -1 otherwise
  std::uint8_t result = MAV_MISSION_ACCEPTED;  // the vehicle's MAV_MISSION_RESULT when Rejected
  int resends = 0;  // messages sent again after a timeout, over the whole upload
};

// One line for a user: "accepted: 12 items", "timeout at item 7", "rejected by the vehicle:
// MAV_MISSION_NO_SPACE (4)", "no answer from the vehicle to MISSION_COUNT", "link lost", ...
std::string describe(const UploadStatus& status);

class MissionUploader {
 public:
  explicit MissionUploader(UploadOptions options = {});

  // Starts a new upload (abandoning any in progress). Items get seq = index and the options'
  // target system and component. Throws InputError for more than 65535 items.
  void start(std::vector<MissionItemInt> items, Millis now);
  void handle(const Message& message, std::uint8_t fromSystem, std::uint8_t fromComponent,
              Millis now);
  void tick(Millis now);    // timeouts and retries
  void cancel(Millis now);  // sends MISSION_ACK(OPERATION_CANCELLED) and fails with Cancelled
  void linkLost(Millis now);

  std::vector<Message> takeOutbox();  // what to send now, in order
  const UploadStatus& status() const { return m_status; }
  bool busy() const { return m_status.state == UploadState::InProgress; }
  const UploadOptions& options() const { return m_options; }

 private:
  enum class Phase { Handshake, Items };
  void onRequest(int seq, Millis now);
  void onAck(const MissionAck& ack);
  void sendItem(int seq);
  void sendCount();
  void fail(UploadError error, int item = -1);
  bool fromVehicle(std::uint8_t fromSystem, std::uint8_t targetSystem) const;

  UploadOptions m_options;
  UploadStatus m_status;
  std::vector<MissionItemInt> m_items;
  std::vector<Message> m_outbox;
  Phase m_phase = Phase::Handshake;
  int m_lastSent = -1;  // the item most recently sent
  bool m_lastItemSent = false;
  int m_retries = 0;  // resends of the message now awaited
  Millis m_deadline = 0;
};

}  // namespace bd::mav
