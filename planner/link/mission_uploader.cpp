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
    case UploadState::Failed:
      break;
  }
  switch (s.error) {
    case UploadError::HandshakeTimeout:
      return "timeout: the vehicle did not answer MISSION_COUNT (" + std::to_string(s.resends + 1) +
             " attempts)";
    case UploadError::ItemTimeout:
      if (s.failedItem == s.total - 1) {  // the protocol's blind spot: the ACK may be what was lost
        return "timeout at item " + std::to_string(s.failedItem) + ofTotal +
               " (no final MISSION_ACK; the vehicle may have accepted: read the mission back)";
      }
      return "timeout at item " + std::to_string(s.failedItem) + ofTotal +
             " (no request for the next item after all retries)";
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
  if (m_retries >= m_options.maxRetries) {
    if (m_phase == Phase::Handshake)
      fail(UploadError::HandshakeTimeout);
    else
      fail(UploadError::ItemTimeout, m_lastSent);
    return;
  }
  ++m_retries;
  ++m_status.resends;
  if (m_phase == Phase::Handshake)
    sendCount();
  else
    sendItem(m_lastSent);
  m_deadline =
      now + (m_phase == Phase::Handshake ? m_options.handshakeTimeout : m_options.itemTimeout);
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
  const bool repeat = m_phase == Phase::Items && seq == m_lastSent;
  m_phase = Phase::Items;
  m_status.acknowledged = std::max(m_status.acknowledged, seq);
  m_retries = 0;  // the vehicle is alive: each request gets the full retry budget
  sendItem(seq);
  // A repeated request is answered at once but leaves the resend timer on its own beat: the
  // vehicle's re-requests and our resends would otherwise lock in phase and merge into one
  // chance per period instead of two.
  if (!repeat)
    m_deadline = now + m_options.itemTimeout;
}

void MissionUploader::onAck(const MissionAck& ack) {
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
