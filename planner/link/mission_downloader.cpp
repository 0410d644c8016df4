// SPDX-License-Identifier: MIT
#include "planner/link/mission_downloader.h"

#include <utility>

#include "planner/link/mission_result_names.h"

namespace bd::mav {

std::string describe(const DownloadStatus& s) {
  const std::string ofTotal = " of " + std::to_string(s.total);
  switch (s.state) {
    case DownloadState::Idle:
      return "no download";
    case DownloadState::InProgress:
      return "downloading: " + std::to_string(s.received) + ofTotal + " items received";
    case DownloadState::Accepted:
      return "read back " + std::to_string(s.total) + " items";
    case DownloadState::Failed:
      break;
  }
  switch (s.error) {
    case DownloadError::HandshakeTimeout:
      return "timeout: the vehicle did not answer MISSION_REQUEST_LIST";
    case DownloadError::ItemTimeout:
      return "timeout at item " + std::to_string(s.failedItem) + ofTotal;
    case DownloadError::Rejected:
      return "refused by the vehicle: " + missionResultName(s.result);
    case DownloadError::Cancelled:
      return "cancelled";
    case DownloadError::LinkLost:
      return "link lost";
    case DownloadError::None:
      break;
  }
  return "failed";
}

MissionDownloader::MissionDownloader(DownloadOptions options) : m_options(options) {}

void MissionDownloader::start(Millis now) {
  m_status = DownloadStatus{};
  m_status.state = DownloadState::InProgress;
  m_items.clear();
  m_phase = Phase::Handshake;
  m_retries = 0;
  MissionRequestList list;
  list.targetSystem = m_options.targetSystem;
  list.targetComponent = m_options.targetComponent;
  m_outbox.emplace_back(list);
  m_deadline = now + m_options.handshakeTimeout;
}

void MissionDownloader::handle(const Message& message, std::uint8_t fromSystem, std::uint8_t,
                               Millis now) {
  if (!busy())
    return;
  if (const auto* c = std::get_if<MissionCount>(&message)) {
    // A second COUNT answers a resent REQUEST_LIST; the first one already started the items.
    if (fromVehicle(fromSystem, c->targetSystem) && c->missionType == MAV_MISSION_TYPE_MISSION &&
        m_phase == Phase::Handshake)
      onCount(*c, now);
  } else if (const auto* i = std::get_if<MissionItemInt>(&message)) {
    if (fromVehicle(fromSystem, i->targetSystem) && i->missionType == MAV_MISSION_TYPE_MISSION &&
        m_phase == Phase::Items)
      onItem(*i, now);
  } else if (const auto* a = std::get_if<MissionAck>(&message)) {
    if (fromVehicle(fromSystem, a->targetSystem) && a->missionType == MAV_MISSION_TYPE_MISSION &&
        a->type != MAV_MISSION_ACCEPTED) {
      m_status.result = a->type;
      fail(DownloadError::Rejected);
    }
  }
}

void MissionDownloader::tick(Millis now) {
  if (!busy() || now < m_deadline)
    return;
  const int budget =
      m_phase == Phase::Handshake ? m_options.handshakeRetries : m_options.maxRetries;
  if (m_retries >= budget) {
    if (m_phase == Phase::Handshake)
      fail(DownloadError::HandshakeTimeout);
    else
      fail(DownloadError::ItemTimeout, static_cast<int>(m_items.size()));
    return;
  }
  ++m_retries;
  ++m_status.resends;
  if (m_phase == Phase::Handshake) {
    MissionRequestList list;
    list.targetSystem = m_options.targetSystem;
    list.targetComponent = m_options.targetComponent;
    m_outbox.emplace_back(list);
    m_deadline = now + m_options.handshakeTimeout;
  } else {
    requestItem(now);
  }
}

void MissionDownloader::cancel(Millis) {
  if (!busy())
    return;
  if (m_phase == Phase::Items)
    sendAck(MAV_MISSION_OPERATION_CANCELLED);
  fail(DownloadError::Cancelled);
}

void MissionDownloader::linkLost(Millis) {
  if (busy())
    fail(DownloadError::LinkLost);
}

std::vector<Message> MissionDownloader::takeOutbox() {
  return std::exchange(m_outbox, {});
}

void MissionDownloader::onCount(const MissionCount& count, Millis now) {
  m_status.total = count.count;
  if (count.count == 0) {
    sendAck(MAV_MISSION_ACCEPTED);
    finish();
    return;
  }
  m_items.reserve(count.count);
  m_phase = Phase::Items;
  m_retries = 0;
  requestItem(now);
}

void MissionDownloader::onItem(const MissionItemInt& item, Millis now) {
  // Anything but the item asked for is a duplicate or stale (dropped; the timer asks again), but
  // it shows the vehicle is there.
  m_retries = 0;
  if (item.seq != m_items.size())
    return;
  m_items.push_back(item);
  m_status.received = static_cast<int>(m_items.size());
  m_retries = 0;
  if (m_status.received == m_status.total) {
    sendAck(MAV_MISSION_ACCEPTED);
    finish();
  } else {
    requestItem(now);
  }
}

void MissionDownloader::requestItem(Millis now) {
  MissionRequestInt request;
  request.targetSystem = m_options.targetSystem;
  request.targetComponent = m_options.targetComponent;
  request.seq = static_cast<std::uint16_t>(m_items.size());
  m_outbox.emplace_back(request);
  m_deadline = now + m_options.itemTimeout;
}

void MissionDownloader::sendAck(std::uint8_t type) {
  MissionAck ack;
  ack.targetSystem = m_options.targetSystem;
  ack.targetComponent = m_options.targetComponent;
  ack.type = type;
  m_outbox.emplace_back(ack);
}

void MissionDownloader::finish() {
  m_status.state = DownloadState::Accepted;
}

void MissionDownloader::fail(DownloadError error, int item) {
  m_status.state = DownloadState::Failed;
  m_status.error = error;
  m_status.failedItem = item;
}

bool MissionDownloader::fromVehicle(std::uint8_t fromSystem, std::uint8_t targetSystem) const {
  return fromSystem == m_options.targetSystem &&
         (targetSystem == 0 || targetSystem == m_options.ownSystem);
}

}  // namespace bd::mav
