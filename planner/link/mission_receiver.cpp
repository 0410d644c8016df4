// SPDX-License-Identifier: MIT
#include "planner/link/mission_receiver.h"

#include <utility>

namespace bd::mav {

MissionReceiver::MissionReceiver(std::uint8_t ownSystem, std::uint8_t ownComponent,
                                 ReceiverOptions options)
    : m_ownSystem(ownSystem), m_ownComponent(ownComponent), m_options(options) {}

void MissionReceiver::handle(const Message& message, std::uint8_t fromSystem,
                             std::uint8_t fromComponent, Millis now) {
  const Peer from{fromSystem, fromComponent};
  if (const auto* c = std::get_if<MissionCount>(&message)) {
    if (addressedToMe(c->targetSystem, c->targetComponent))
      onCount(*c, from, now);
  } else if (const auto* i = std::get_if<MissionItemInt>(&message)) {
    if (addressedToMe(i->targetSystem, i->targetComponent))
      onItem(*i, from, now);
  } else if (const auto* a = std::get_if<MissionAck>(&message)) {
    if (addressedToMe(a->targetSystem, a->targetComponent))
      onAck(*a, from);
  } else if (const auto* l = std::get_if<MissionRequestList>(&message)) {
    if (!addressedToMe(l->targetSystem, l->targetComponent))
      return;
    if (l->missionType == MAV_MISSION_TYPE_MISSION)
      onRequestList(from, now);
    else
      sendAck(from, MAV_MISSION_UNSUPPORTED, l->missionType);
  } else if (const auto* r = std::get_if<MissionRequestInt>(&message)) {
    if (addressedToMe(r->targetSystem, r->targetComponent) &&
        r->missionType == MAV_MISSION_TYPE_MISSION)
      onRequest(r->seq, from, now);
  } else if (const auto* r = std::get_if<MissionRequest>(&message)) {
    if (addressedToMe(r->targetSystem, r->targetComponent) &&
        r->missionType == MAV_MISSION_TYPE_MISSION)
      onRequest(r->seq, from, now);
  } else if (const auto* x = std::get_if<MissionClearAll>(&message)) {
    if (!addressedToMe(x->targetSystem, x->targetComponent))
      return;
    if (x->missionType == MAV_MISSION_TYPE_MISSION || x->missionType == MAV_MISSION_TYPE_ALL)
      onClearAll(from, x->missionType);
    else
      sendAck(from, MAV_MISSION_UNSUPPORTED, x->missionType);
  }
}

void MissionReceiver::tick(Millis now) {
  if (m_finalAckRepeats > 0 && now >= m_finalAckDue) {
    --m_finalAckRepeats;
    m_finalAckDue = now + m_options.itemTimeout;
    sendAck(m_lastUploader, MAV_MISSION_ACCEPTED);
  }
  if (m_receiving && m_options.giveUpAfter > 0 && now - m_lastAccepted >= m_options.giveUpAfter) {
    giveUp();
  } else if (m_receiving && now >= m_deadline) {
    if (m_options.giveUpAfter > 0 || m_retries < m_options.maxRetries) {
      ++m_retries;
      requestExpected(now);
    } else {
      // The uploader went silent: cancel, as the mission protocol asks, and keep the old mission.
      giveUp();
    }
  }
  if (m_serving && now >= m_serveDeadline)
    m_serving = false;
}

void MissionReceiver::giveUp() {
  m_receiving = false;
  m_incoming.clear();
  if (m_options.cancelAckOnTimeout)
    sendAck(m_uploader, MAV_MISSION_OPERATION_CANCELLED);
  if (*m_options.timeoutText != '\0')
    m_outbox.emplace_back(StatusText{MAV_SEVERITY_WARNING, m_options.timeoutText, 0, 0});
}

bool MissionReceiver::acceptsFrame(std::uint8_t frame) const {
  if (frame == MAV_FRAME_LOCAL_NED)
    return m_options.acceptLocalFrame;
  switch (frame) {
    case MAV_FRAME_GLOBAL:
    case MAV_FRAME_GLOBAL_RELATIVE_ALT:
    case MAV_FRAME_GLOBAL_INT:
    case MAV_FRAME_GLOBAL_RELATIVE_ALT_INT:
      return m_options.acceptGlobalFrames;
    default:
      return false;
  }
}

std::vector<Message> MissionReceiver::takeOutbox() {
  return std::exchange(m_outbox, {});
}

void MissionReceiver::onCount(const MissionCount& count, Peer from, Millis now) {
  if (count.missionType != MAV_MISSION_TYPE_MISSION) {
    sendAck(from, MAV_MISSION_UNSUPPORTED, count.missionType);
    return;
  }
  if (m_receiving && m_options.denyOtherUploader && !(from == m_uploader)) {
    sendAck(from, MAV_MISSION_DENIED);  // one upload at a time (ArduPilot)
    return;
  }
  m_serving = false;
  m_finalAckRepeats = 0;
  // A new COUNT while receiving restarts: the partial mission is dropped.
  m_receiving = false;
  m_incoming.clear();
  if (count.count > m_options.capacity) {
    sendAck(from, MAV_MISSION_NO_SPACE);
    m_outbox.emplace_back(StatusText{
        MAV_SEVERITY_WARNING,
        "Only " + std::to_string(m_options.capacity) + " items are supported", 0, 0});
    return;
  }
  m_uploader = from;
  m_count = count.count;
  m_lastAccepted = now;
  if (m_options.storage == ReceiverOptions::Storage::InPlace &&
      m_mission.size() > static_cast<std::size_t>(m_count))
    m_mission.resize(static_cast<std::size_t>(m_count));  // truncated at once (ArduPilot)
  if (m_count == 0) {
    accept(now);
    return;
  }
  m_receiving = true;
  m_incoming.reserve(static_cast<std::size_t>(m_count));
  m_expected = 0;
  m_retries = 0;
  requestExpected(now);
}

void MissionReceiver::onItem(const MissionItemInt& item, Peer from, Millis now) {
  if (item.missionType != MAV_MISSION_TYPE_MISSION)
    return;
  if (!m_receiving) {
    onLateItem(item, from);
    return;
  }
  if (item.seq != m_expected) {
    onOutOfSequence(from, now);
    return;
  }
  if (!(from == m_uploader)) {
    if (m_options.denyOtherUploader)
      sendAck(from, MAV_MISSION_DENIED);
    return;
  }
  if (!acceptsFrame(item.frame)) {
    abortReceiving(from, MAV_MISSION_UNSUPPORTED_FRAME);
    return;
  }
  if (item.command != MAV_CMD_NAV_WAYPOINT) {
    abortReceiving(from, MAV_MISSION_UNSUPPORTED);
    return;
  }
  store(item);
  ++m_expected;
  m_retries = 0;
  m_lastAccepted = now;
  if (m_expected == m_count)
    accept(now);
  else
    requestExpected(now);
}

void MissionReceiver::store(const MissionItemInt& item) {
  if (m_options.storage == ReceiverOptions::Storage::SwapWhenComplete) {
    m_incoming.push_back(item);
    return;
  }
  const auto slot = static_cast<std::size_t>(item.seq);
  if (m_mission.size() <= slot)
    m_mission.resize(slot + 1);
  m_mission[slot] = item;
}

// An item while no upload is open.
void MissionReceiver::onLateItem(const MissionItemInt& item, Peer from) {
  // The uploader resends the last item when our final ACK was lost: say it again. Anything
  // else outside an upload is stale (and a restarted vehicle holds no partial mission).
  const bool repeatOfLast = m_haveLastUploader && from == m_lastUploader && !m_mission.empty() &&
                            item == m_mission.back();
  switch (m_options.lateItem) {
    case ReceiverOptions::LateItem::AckLastElseIgnore:
      if (repeatOfLast)
        sendAck(from, MAV_MISSION_ACCEPTED);
      break;
    case ReceiverOptions::LateItem::AckLastElseError:
      sendAck(from, repeatOfLast ? MAV_MISSION_ACCEPTED : MAV_MISSION_ERROR);
      break;
    case ReceiverOptions::LateItem::Error:
      sendAck(from, MAV_MISSION_ERROR);
      break;
  }
}

void MissionReceiver::onOutOfSequence(Peer from, Millis now) {
  switch (m_options.outOfSequence) {
    case ReceiverOptions::OutOfSequence::Rerequest:
      // Out of sequence (a duplicate, or a resend that crossed our request): dropped, and the
      // expected item requested again, as the mission protocol says, unless we just did (else one
      // duplicate would echo back and forth for ever). The uploader is alive: the retry count
      // starts again, and the timer keeps its own beat.
      if (!(from == m_uploader))
        return;
      m_retries = 0;
      if (now - m_lastRequest >= m_options.itemTimeout / 2)
        sendRequest(now);
      return;
    case ReceiverOptions::OutOfSequence::NackInvalidSequence:
      sendAck(from, MAV_MISSION_INVALID_SEQUENCE);  // the transfer stays open
      return;
    case ReceiverOptions::OutOfSequence::Ignore:
      return;
  }
}

void MissionReceiver::onAck(const MissionAck& ack, Peer from) {
  if (ack.missionType != MAV_MISSION_TYPE_MISSION)
    return;
  // The uploader's ACK during an upload can only be a cancel (or an error): drop the partial.
  if (m_receiving && from == m_uploader) {
    m_receiving = false;
    m_incoming.clear();
  }
  // The downloader's ACK ends the download, whatever its result.
  if (m_serving && from == m_downloader)
    m_serving = false;
}

void MissionReceiver::onRequestList(Peer from, Millis now) {
  if (m_receiving) {  // one transfer at a time
    sendAck(from, MAV_MISSION_DENIED);
    return;
  }
  m_serving = true;
  m_downloader = from;
  m_serveDeadline = now + m_options.serveTimeout;
  MissionCount count;
  count.targetSystem = from.system;
  count.targetComponent = from.component;
  count.count = static_cast<std::uint16_t>(m_mission.size());
  m_outbox.emplace_back(count);
}

void MissionReceiver::onRequest(int seq, Peer from, Millis now) {
  if (!m_serving || !(from == m_downloader))
    return;
  if (seq >= static_cast<int>(m_mission.size())) {
    sendAck(from, MAV_MISSION_INVALID_SEQUENCE);
    m_serving = false;
    return;
  }
  MissionItemInt item = m_options.homeAtZero && seq == 0 ? m_home
                                                          : m_mission[static_cast<std::size_t>(seq)];
  item.seq = static_cast<std::uint16_t>(seq);
  item.targetSystem = from.system;
  item.targetComponent = from.component;
  m_outbox.emplace_back(item);
  m_serveDeadline = now + m_options.serveTimeout;
}

void MissionReceiver::onClearAll(Peer from, std::uint8_t missionType) {
  m_finalAckRepeats = 0;
  m_receiving = false;
  m_incoming.clear();
  m_mission.clear();
  m_haveLastUploader = false;
  ++m_acceptedCount;
  sendAck(from, MAV_MISSION_ACCEPTED, missionType);
}

void MissionReceiver::requestExpected(Millis now) {
  sendRequest(now);
  m_deadline = now + m_options.itemTimeout;
}

void MissionReceiver::sendRequest(Millis now) {
  m_lastRequest = now;
  const auto seq = static_cast<std::uint16_t>(m_expected);
  if (m_options.requestWithMissionRequest)
    m_outbox.emplace_back(MissionRequest{m_uploader.system, m_uploader.component, seq});
  else
    m_outbox.emplace_back(MissionRequestInt{m_uploader.system, m_uploader.component, seq});
}

void MissionReceiver::abortReceiving(Peer to, std::uint8_t result) {
  m_receiving = false;
  m_incoming.clear();
  sendAck(to, result);
}

void MissionReceiver::accept(Millis now) {
  if (m_options.storage == ReceiverOptions::Storage::SwapWhenComplete)
    m_mission = std::exchange(m_incoming, {});
  else
    m_mission.resize(static_cast<std::size_t>(m_count));
  m_receiving = false;
  ++m_acceptedCount;
  m_lastUploader = m_uploader;
  m_haveLastUploader = true;
  sendAck(m_uploader, MAV_MISSION_ACCEPTED);
  m_finalAckRepeats = m_count > 0 ? m_options.finalAckRepeats : 0;
  m_finalAckDue = now + m_options.itemTimeout;
}

void MissionReceiver::sendAck(Peer to, std::uint8_t result, std::uint8_t missionType) {
  MissionAck ack;
  ack.targetSystem = to.system;
  ack.targetComponent = to.component;
  ack.type = result;
  ack.missionType = missionType;
  m_outbox.emplace_back(ack);
}

bool MissionReceiver::addressedToMe(std::uint8_t targetSystem, std::uint8_t targetComponent) const {
  return (targetSystem == 0 || targetSystem == m_ownSystem) &&
         (targetComponent == 0 || targetComponent == m_ownComponent);
}

}  // namespace bd::mav
