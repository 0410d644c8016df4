// SPDX-License-Identifier: MIT
// The workstation side of a mission upload (https://mavlink.io/en/services/mission.html):
// MISSION_COUNT, the vehicle requests every item by sequence number, the vehicle's MISSION_ACK ends
// it. Bytes and time come from outside: feed handle() with decoded messages and tick() with the
// clock, send what takeOutbox() returns.
//
// The vehicle drives the item phase: it asks for each item and asks again when one does not come
// (ArduPilot every 1 s and gives up after 8 s, MissionItemProtocol::update; PX4 every 250 ms). So
// the uploader answers every request at once and never re-sends an item unasked (a re-sent item
// ArduPilot has already stored is answered MISSION_ACK INVALID_SEQUENCE, and one after the
// transfer ended MAV_MISSION_ERROR: GCS_Common.cpp, handle_mission_item). INVALID_SEQUENCE does not
// end the upload (the mission protocol: the receiver re-requests). Only MISSION_COUNT is re-sent,
// as the protocol says, while no request has come. When the last item has gone out and no final
// ACK comes, or an error ACK comes that may answer a duplicate of it, the upload ends Unconfirmed:
// the vehicle may hold the mission, and only a download can tell (MissionControl does one).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "planner/link/link_clock.h"
#include "planner/link/messages.h"

namespace bd::mav {

struct UploadOptions {
  Millis handshakeTimeout = 1500;  // MISSION_COUNT -> first request
  int maxRetries = 5;              // MISSION_COUNT resends before the upload fails
  // No request (nor ACK) from the vehicle this long after the last one: the upload fails. Longer
  // than the slowest vehicle's own give-up time (ArduPilot: 8 s after the last good item).
  Millis itemTimeout = 10000;
  // The last item sent, no final ACK this long: Unconfirmed (ArduPilot ACKs at once).
  Millis finalAckTimeout = 3000;
  std::uint8_t targetSystem = 1, targetComponent = 1;  // the vehicle
  std::uint8_t ownSystem = 255, ownComponent = 190;    // messages addressed elsewhere are ignored
};

// Unconfirmed: every item was sent but no final MISSION_ACK ACCEPTED came (lost, or an error ACK
// that may answer a duplicate): the vehicle may hold the mission; read it back to know.
enum class UploadState { Idle, InProgress, Accepted, Unconfirmed, Failed };
enum class UploadError {
  None,
  HandshakeTimeout,  // no request for the first item after all MISSION_COUNT retries
  ItemTimeout,       // no request for the next item within itemTimeout after failedItem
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
  int resends = 0;  // MISSION_COUNTs sent again after a timeout
  int nacks = 0;    // MISSION_ACK INVALID_SEQUENCE received (the upload went on)
  int repeats = 0;  // requests for an item already sent (answered again)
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
  // The items as sent (seq and targets set): what a read-back is compared with.
  const std::vector<MissionItemInt>& items() const { return m_items; }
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
  int m_retries = 0;  // MISSION_COUNT resends
  Millis m_deadline = 0;
};

}  // namespace bd::mav
