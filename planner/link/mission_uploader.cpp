// SPDX-License-Identifier: MIT
#include "planner/link/mission_uploader.h"

#include <algorithm>
#include <utility>

#include "planner/core/input_error.h"
#include "planner/link/mission_items.h"
#include "planner/link/mission_result_names.h"

namespace bd::mav {

std::string describe(const UploadStatus& s) {
  const std::string ofTotal = " of " + std::to_string(s.total);
  switch (s.state) {
    case UploadState::Idle:
      return "no upload";
    case UploadState::InProgress:
      return "uploading: " + std::to_string(s.acknowledged) + ofTotal + " items acknowledged";
    case UploadState::Accepted:
      return "accepted by the vehicle: " + std::to_string(s.total) + " items";
    case UploadState::Unconfirmed:
      return "all " + std::to_string(s.total) +
             " items sent, no final MISSION_ACK ACCEPTED (the vehicle may hold the mission: read "
             "it back)";
    case UploadState::Failed:
      break;
  }
  switch (s.error) {
    case UploadError::HandshakeTimeout:
      return "timeout: the vehicle did not answer MISSION_COUNT (" + std::to_string(s.resends + 1) +
             " attempts)";
    case UploadError::ItemTimeout:
      return "timeout at item " + std::to_string(s.failedItem) + ofTotal +
             " (the vehicle stopped asking for items)";
    case UploadError::Rejected:
      return "rejected by the vehicle: " + missionResultName(s.result);
    case UploadError::Cancelled:
      return "cancelled";
    case UploadError::LinkLost:
      return "link lost";
    case UploadError::InvalidRequest:
      return "the vehicle requested item " + std::to_string(s.failedItem) + " of a mission of " +
             std::to_string(s.total) + " items";
    case UploadError::None:
      break;
  }
  return "failed";
}

MissionUploader::MissionUploader(UploadOptions options) : m_options(options) {}

void MissionUploader::start(std::vector<MissionItemInt> items, Millis now) {
  if (items.size() > kMaxMissionItems) {
    throw InputError("a mission holds at most " + std::to_string(kMaxMissionItems) +
                     " items; this one has " + std::to_string(items.size()));
  }
  for (std::size_t i = 0; i < items.size(); ++i) {
    items[i].seq = static_cast<std::uint16_t>(i);
    items[i].targetSystem = m_options.targetSystem;
    items[i].targetComponent = m_options.targetComponent;
  }
  m_items = std::move(items);
  m_status = UploadStatus{};
  m_status.state = UploadState::InProgress;
  m_status.total = static_cast<int>(m_items.size());
  m_phase = Phase::Handshake;
  m_lastSent = -1;
  m_lastItemSent = false;
  m_retries = 0;
  sendCount();
  m_deadline = now + m_options.handshakeTimeout;
}

void MissionUploader::handle(const Message& message, std::uint8_t fromSystem, std::uint8_t,
                             Millis now) {
  if (!busy())
    return;
  if (const auto* r = std::get_if<MissionRequestInt>(&message)) {
    if (fromVehicle(fromSystem, r->targetSystem) && r->missionType == MAV_MISSION_TYPE_MISSION)
      onRequest(r->seq, now);
  } else if (const auto* r = std::get_if<MissionRequest>(&message)) {
    if (fromVehicle(fromSystem, r->targetSystem) && r->missionType == MAV_MISSION_TYPE_MISSION)
      onRequest(r->seq, now);
  } else if (const auto* a = std::get_if<MissionAck>(&message)) {
    if (fromVehicle(fromSystem, a->targetSystem) && a->missionType == MAV_MISSION_TYPE_MISSION)
      onAck(*a);
  }
}

void MissionUploader::tick(Millis now) {
  if (!busy() || now < m_deadline)
    return;
  if (m_phase == Phase::Items) {
    // Items are never re-sent unasked: the vehicle re-requests what it misses.
    if (m_lastItemSent)
      m_status.state = UploadState::Unconfirmed;
    else
      fail(UploadError::ItemTimeout, m_lastSent);
    return;
  }
  if (m_retries >= m_options.maxRetries) {
    fail(UploadError::HandshakeTimeout);
    return;
  }
  ++m_retries;
  ++m_status.resends;
  sendCount();
  m_deadline = now + m_options.handshakeTimeout;
}

void MissionUploader::cancel(Millis) {
  if (!busy())
    return;
  MissionAck ack;
  ack.targetSystem = m_options.targetSystem;
  ack.targetComponent = m_options.targetComponent;
  ack.type = MAV_MISSION_OPERATION_CANCELLED;
  m_outbox.emplace_back(ack);
  fail(UploadError::Cancelled);
}

void MissionUploader::linkLost(Millis) {
  if (busy())
    fail(UploadError::LinkLost);
}

std::vector<Message> MissionUploader::takeOutbox() {
  return std::exchange(m_outbox, {});
}

void MissionUploader::onRequest(int seq, Millis now) {
  if (seq >= m_status.total) {
    // Nothing sensible can follow a request past the end: end the vehicle's side too.
    MissionAck ack;
    ack.targetSystem = m_options.targetSystem;
    ack.targetComponent = m_options.targetComponent;
    ack.type = MAV_MISSION_INVALID_SEQUENCE;
    m_outbox.emplace_back(ack);
    fail(UploadError::InvalidRequest, seq);
    return;
  }
  if (m_phase == Phase::Items && seq <= m_lastSent)
    ++m_status.repeats;
  m_phase = Phase::Items;
  m_status.acknowledged = std::max(m_status.acknowledged, seq);
  sendItem(seq);
  m_deadline = now + (m_lastItemSent ? m_options.finalAckTimeout : m_options.itemTimeout);
}

void MissionUploader::onAck(const MissionAck& ack) {
  if (ack.type == MAV_MISSION_INVALID_SEQUENCE && m_phase == Phase::Items) {
    // A duplicate item (or one that crossed a re-request): the vehicle keeps the transfer open
    // and asks again for what it needs.
    ++m_status.nacks;
    return;
  }
  if (ack.type == MAV_MISSION_ERROR && m_lastItemSent) {
    // ArduPilot's answer to an item that arrives after it completed the transfer: our last item
    // came twice and the first ACK was lost; the mission may well be stored.
    m_status.result = ack.type;
    m_status.state = UploadState::Unconfirmed;
    return;
  }
  if (ack.type != MAV_MISSION_ACCEPTED) {
    m_status.result = ack.type;
    fail(UploadError::Rejected);
    return;
  }
  // An ACCEPTED before the last item went out is a stale ACK of an earlier transfer.
  if (!m_lastItemSent && m_status.total > 0)
    return;
  m_status.acknowledged = m_status.total;
  m_status.state = UploadState::Accepted;
}

void MissionUploader::sendItem(int seq) {
  m_outbox.emplace_back(m_items[static_cast<std::size_t>(seq)]);
  m_lastSent = seq;
  if (seq == m_status.total - 1)
    m_lastItemSent = true;
}

void MissionUploader::sendCount() {
  MissionCount count;
  count.targetSystem = m_options.targetSystem;
  count.targetComponent = m_options.targetComponent;
  count.count = static_cast<std::uint16_t>(m_status.total);
  count.missionType = MAV_MISSION_TYPE_MISSION;
  m_outbox.emplace_back(count);
}

void MissionUploader::fail(UploadError error, int item) {
  m_status.state = UploadState::Failed;
  m_status.error = error;
  m_status.failedItem = item;
}

bool MissionUploader::fromVehicle(std::uint8_t fromSystem, std::uint8_t targetSystem) const {
  return fromSystem == m_options.targetSystem &&
         (targetSystem == 0 || targetSystem == m_options.ownSystem);
}

}  // namespace bd::mav
