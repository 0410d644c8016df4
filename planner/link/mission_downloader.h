// SPDX-License-Identifier: MIT
// The workstation side of a mission download (reads the vehicle's mission back, e.g. to verify an
// upload): MISSION_REQUEST_LIST, the vehicle's MISSION_COUNT, a MISSION_REQUEST_INT per item, and
// our MISSION_ACK at the end. Same shape as MissionUploader.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "planner/link/link_clock.h"
#include "planner/link/messages.h"

namespace bd::mav {

// The requesting side's timing, as for MissionReceiver (the side that asks for items): ask again
// every 125 ms, give up after 40 requests in a row with no word from the vehicle (5 s). With the
// protocol's 250 ms x 5 retries a 1,000-item read-back at 1% corrupted bytes and 5% dropped frames
// failed within its first 100 items in every seed tried.
struct DownloadOptions {
  Millis handshakeTimeout = 1500;  // MISSION_REQUEST_LIST -> MISSION_COUNT
  int handshakeRetries = 5;
  Millis itemTimeout = 125;  // MISSION_REQUEST_INT -> the item, else the request again
  int maxRetries = 39;       // item requests in a row with no word from the vehicle
  std::uint8_t targetSystem = 1, targetComponent = 1;
  std::uint8_t ownSystem = 255, ownComponent = 190;
};

enum class DownloadState { Idle, InProgress, Accepted, Failed };
enum class DownloadError { None, HandshakeTimeout, ItemTimeout, Rejected, Cancelled, LinkLost };

struct DownloadStatus {
  DownloadState state = DownloadState::Idle;
  DownloadError error = DownloadError::None;
  int received = 0;
  int total = 0;
  int failedItem = -1;
  std::uint8_t result = MAV_MISSION_ACCEPTED;  // the vehicle's MAV_MISSION_RESULT when Rejected
  int resends = 0;
};

std::string describe(const DownloadStatus& status);

class MissionDownloader {
 public:
  explicit MissionDownloader(DownloadOptions options = {});

  void start(Millis now);
  void handle(const Message& message, std::uint8_t fromSystem, std::uint8_t fromComponent,
              Millis now);
  void tick(Millis now);
  void cancel(Millis now);  // sends MISSION_ACK(OPERATION_CANCELLED) when items were requested
  void linkLost(Millis now);

  std::vector<Message> takeOutbox();
  const DownloadStatus& status() const { return m_status; }
  bool busy() const { return m_status.state == DownloadState::InProgress; }
  // The mission read back; complete only when status().state == Accepted.
  const std::vector<MissionItemInt>& items() const { return m_items; }

 private:
  enum class Phase { Handshake, Items };
  void onCount(const MissionCount& count, Millis now);
  void onItem(const MissionItemInt& item, Millis now);
  void requestItem(Millis now);
  void sendAck(std::uint8_t type);
  void finish();
  void fail(DownloadError error, int item = -1);
  bool fromVehicle(std::uint8_t fromSystem, std::uint8_t targetSystem) const;

  DownloadOptions m_options;
  DownloadStatus m_status;
  std::vector<MissionItemInt> m_items;
  std::vector<Message> m_outbox;
  Phase m_phase = Phase::Handshake;
  int m_retries = 0;
  Millis m_deadline = 0;
};

}  // namespace bd::mav
