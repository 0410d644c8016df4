// SPDX-License-Identifier: MIT
// The vehicle side of the mission protocol: receives an upload, serves downloads, clears. By
// default (the generic vehicle, the reference for a robot's onboard receiver in PROTOCOL.md) it
// receives into a new buffer and swaps it in only when complete (the previous mission survives
// any failed upload) and accepts MAV_FRAME_LOCAL_NED + MAV_CMD_NAV_WAYPOINT items. The options'
// behaviour fields make it receive as ArduPilot or PX4 do (receiverOptionsFor in autopilot.h's
// simulator counterpart, simulated_autopilot.h; each behaviour is cited there).
#pragma once

#include <cstdint>
#include <vector>

#include "planner/link/link_clock.h"
#include "planner/link/messages.h"

namespace bd::mav {

// The vehicle's own timing (the workstation side keeps the mission protocol's 250 ms and 5
// retries): it asks twice per uploader period and gives up only after 5 s without a word from the
// uploader (PX4 re-requests every 500 ms and gives up after 5 s: receiverOptionsFor). With the protocol's 250 ms x 5
// retries here too, a 1,000-item upload at 1% corrupted bytes and 5% dropped frames failed in about
// one run in three (a model of the link over 400 seeds); with these values 1 in 4,000
// (PROTOCOL.md).
struct ReceiverOptions {
  Millis itemTimeout = 125;    // request sent -> the item, else the request again
  int maxRetries = 39;         // requests in a row with no word from the uploader, then cancel
  // > 0: give up this long after the last accepted item instead (ArduPilot 8 s, PX4 5 s).
  Millis giveUpAfter = 0;
  int capacity = 65535;        // more items -> MISSION_ACK(NO_SPACE)
  Millis serveTimeout = 5000;  // download served: silence longer than this ends it
  int finalAckRepeats = 3;     // the final ACK said again, unasked, itemTimeout apart

  // How the receiver behaves where the autopilots differ.
  enum class OutOfSequence {
    Rerequest,            // request the expected item again at once (generic)
    NackInvalidSequence,  // MISSION_ACK INVALID_SEQUENCE, the transfer stays open (ArduPilot)
    Ignore,               // silently dropped; the retry timer asks again (PX4)
  };
  OutOfSequence outOfSequence = OutOfSequence::Rerequest;
  // SwapWhenComplete: the previous mission survives a failed upload (generic, PX4). InPlace:
  // MISSION_COUNT truncates the mission to the new count and each item overwrites its slot as it
  // arrives, so a failed upload leaves a mixed mission (ArduPilot).
  enum class Storage { SwapWhenComplete, InPlace };
  Storage storage = Storage::SwapWhenComplete;
  // An item after the transfer ended: a repeat of the mission's last item is ACKed ACCEPTED again
  // (generic, PX4), anything else is ignored (generic) or answered MAV_MISSION_ERROR (PX4); or
  // every such item is answered MAV_MISSION_ERROR (ArduPilot).
  enum class LateItem { AckLastElseIgnore, AckLastElseError, Error };
  LateItem lateItem = LateItem::AckLastElseIgnore;
  bool cancelAckOnTimeout = true;  // MISSION_ACK OPERATION_CANCELLED when giving up (not PX4)
  const char* timeoutText = "";    // STATUSTEXT when giving up ("" none)
  bool requestWithMissionRequest = false;  // ask with the deprecated MISSION_REQUEST (ArduPilot)
  bool denyOtherUploader = false;  // a second station's COUNT or item while receiving: DENIED
  bool acceptLocalFrame = true;    // MAV_FRAME_LOCAL_NED waypoints
  bool acceptGlobalFrames = false;  // the GLOBAL (relative alt) frames, _INT or not
  // Seq 0 is home: the item uploaded there is stored but a download of seq 0 returns home().
  bool homeAtZero = false;
};

class MissionReceiver {
 public:
  explicit MissionReceiver(std::uint8_t ownSystem, std::uint8_t ownComponent,
                           ReceiverOptions options = {});

  void handle(const Message& message, std::uint8_t fromSystem, std::uint8_t fromComponent,
              Millis now);
  void tick(Millis now);
  std::vector<Message> takeOutbox();

  // The mission held: the last accepted one (InPlace storage: also what a failed upload left).
  const std::vector<MissionItemInt>& mission() const { return m_mission; }
  // The item a download of seq 0 returns when options.homeAtZero (the vehicle's home).
  void setHome(const MissionItemInt& home) { m_home = home; }
  std::uint64_t acceptedCount() const { return m_acceptedCount; }  // +1 per upload or clear
  bool receiving() const { return m_receiving; }
  bool serving() const { return m_serving; }
  int expectedItem() const { return m_expected; }  // while receiving: the item requested

 private:
  struct Peer {
    std::uint8_t system = 0, component = 0;
    bool operator==(const Peer&) const = default;
  };
  void onCount(const MissionCount& count, Peer from, Millis now);
  void onItem(const MissionItemInt& item, Peer from, Millis now);
  void onLateItem(const MissionItemInt& item, Peer from);
  void onOutOfSequence(Peer from, Millis now);
  void store(const MissionItemInt& item);
  void onAck(const MissionAck& ack, Peer from);
  void onRequestList(Peer from, Millis now);
  void onRequest(int seq, Peer from, Millis now);
  void onClearAll(Peer from, std::uint8_t missionType);
  void requestExpected(Millis now);  // and re-arms the item timeout
  void sendRequest(Millis now);
  void abortReceiving(Peer to, std::uint8_t result);
  void accept(Millis now);
  void sendAck(Peer to, std::uint8_t result, std::uint8_t missionType = MAV_MISSION_TYPE_MISSION);
  bool addressedToMe(std::uint8_t targetSystem, std::uint8_t targetComponent) const;

  bool acceptsFrame(std::uint8_t frame) const;
  void giveUp();

  std::uint8_t m_ownSystem, m_ownComponent;
  ReceiverOptions m_options;
  MissionItemInt m_home;
  Millis m_lastAccepted = 0;  // the last item accepted (giveUpAfter counts from it)
  std::vector<MissionItemInt> m_mission;  // the last accepted mission
  std::uint64_t m_acceptedCount = 0;
  std::vector<Message> m_outbox;

  // Receiving an upload.
  bool m_receiving = false;
  Peer m_uploader;
  std::vector<MissionItemInt> m_incoming;
  int m_count = 0;
  int m_expected = 0;
  int m_retries = 0;
  Millis m_deadline = 0;
  Millis m_lastRequest = 0;
  // The final ACK said again, unasked: a lost final ACK is the protocol's weak spot.
  int m_finalAckRepeats = 0;
  Millis m_finalAckDue = 0;
  // Who uploaded the mission now held: a resent last item gets the ACK again (lost final ACK).
  Peer m_lastUploader;
  bool m_haveLastUploader = false;

  // Serving a download.
  bool m_serving = false;
  Peer m_downloader;
  Millis m_serveDeadline = 0;
};

}  // namespace bd::mav
