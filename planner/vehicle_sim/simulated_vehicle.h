// SPDX-License-Identifier: MIT
// The robot simulator's core (the vehicle side of the robot link, `bulldozer-robot-sim`): stores
// uploaded missions (MissionReceiver), answers the robot commands, drives a unicycle along the
// mission with the product's tracking controller and reports HEARTBEAT, ODOMETRY,
// LOCAL_POSITION_NED, MISSION_CURRENT, MISSION_ITEM_REACHED and STATUSTEXT. Messages in, messages
// out and a clock: the same messages at the same times give the same poses. PROTOCOL.md (section
// "The robot simulator") says what it implements.
//
// VehicleOptions::autopilot makes it behave as that autopilot's source does (PROTOCOL.md,
// "Autopilots"): the generic vehicle speaks this project's own command set; ArduPilot Rover and
// PX4 take global waypoints, arm and switch modes as they do, and stream GLOBAL_POSITION_INT and
// ATTITUDE (simulated_autopilot.cpp holds what differs, with the citations).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "planner/core/geo_datum.h"
#include "planner/core/geometry.h"
#include "planner/core/occupancy_grid.h"
#include "planner/link/autopilot.h"
#include "planner/link/link_clock.h"
#include "planner/link/messages.h"
#include "planner/link/mission_receiver.h"
#include "planner/link/mission_reference.h"
#include "planner/link/waypoint_progress.h"
#include "planner/tracking/kanayama_controller.h"
#include "planner/tracking/pose.h"
#include "planner/tracking/reference_trajectory.h"
#include "planner/tracking/robot_profile.h"

namespace bd::mav {

// Idle: no mission started. Driving: following the reference (or braking to rest before a new
// one starts). Paused: braking to rest, then holding; continue resumes. Holding: stopped by a
// disarm, the mission ended. EmergencyStopped: wheels stopped at once, until a new start.
// Finished: the last waypoint reached and the robot settled on it.
enum class VehicleMode { Idle, Driving, Paused, Holding, EmergencyStopped, Finished };
const char* vehicleModeName(VehicleMode mode);  // "Idle", "Driving", ...

inline constexpr double kPhysicsStep = 0.01;      // s of simulated time (100 Hz)
inline constexpr Millis kHeartbeatPeriod = 1000;  // wall-clock ms, as every rate below
inline constexpr Millis kPosePeriod = 100;
inline constexpr Millis kMissionCurrentPeriod = 1000;

struct VehicleOptions {
  std::uint8_t system = 1, component = 1;
  RobotProfile profile = pioneer3dxProfile();
  KanayamaGains gains;
  TrajectoryOptions trajectory;  // the reference's speed and smoothing, as trackPath's
  double speedFactor = 1.0;      // simulated time = wall time x speedFactor
  // Where the robot stands until its first start (map frame; PROTOCOL.md, "Where the robot
  // starts"). initialPose: exactly there (--start-pose). Else initialPosition (a map's default
  // start): there, turned to face the first waypoint of the first accepted mission. Else at
  // (0, 0, 0) until the first accepted mission, then on its first waypoint facing the next one,
  // as if carried there. Once the robot has been started it is never placed again.
  std::optional<Pose2> initialPose;
  std::optional<Point2> initialPosition;
  // With a map the corners keep the robot's clearance on it, as the tracking panel's do.
  std::optional<OccupancyGrid> map;
  // The mission receiver's timing and behaviour; nullopt: the autopilot's (receiverOptionsFor).
  std::optional<ReceiverOptions> receiver;
  Autopilot autopilot = Autopilot::Generic;
  // Where the map lies on the Earth: global waypoints and GLOBAL_POSITION_INT go through it.
  // Required by the ArduPilot and PX4 vehicles (they take global waypoints only).
  std::optional<GeoDatum> datum;
  // Not empty: every arming is refused with this reason, sent as the autopilot words it
  // ("PreArm: ..." on ArduPilot, "Preflight Fail: ..." on PX4).
  std::string prearmFailure;
  // > 0: s (wall clock) without a ground-station HEARTBEAT, after one was seen, before the vehicle
  // holds (ArduPilot's FS_GCS_ENABLE with FS_ACTION Hold); 0: off, as the autopilots' default.
  double gcsFailsafeTimeout = 0.0;
  // m: a waypoint is reached within this of its pass point (waypoint_progress.h), unless the
  // item's own acceptance radius (MISSION_ITEM_INT param2) is larger than 0.
  double reachTolerance = 0.05;
  // After the reference ends the robot regulates onto the last waypoint until it is this close
  // (m), for at most settleTime (s of simulated time); then the mission is finished.
  double goalTolerance = 0.01;
  double settleTime = 3.0;
};

// What happened, for a log (the simulator prints one line each); most also go out as STATUSTEXT.
struct VehicleEvent {
  enum class Kind {
    MissionAccepted,
    Started,
    Reached,
    Paused,
    Continued,
    Stopped,
    EmergencyStopped,
    Finished,
    Failed,   // a reference could not be built (e.g. a waypoint outside the map)
    Refused,  // a command answered other than ACCEPTED (the text says why)
    Placed,   // put where the first mission starts (or turned to face it) before any start
    Failsafe,  // the GCS-loss failsafe triggered or cleared
  };
  Kind kind = Kind::MissionAccepted;
  int seq = -1;  // Reached: the waypoint; MissionAccepted: the waypoint count
  std::string text;
};

// The mission receiver as the autopilot's own (simulated_autopilot.cpp cites each behaviour).
ReceiverOptions receiverOptionsFor(Autopilot autopilot);

class SimulatedVehicle {
 public:
  // Throws InputError for a bad profile, gains, speed factor or tolerance.
  explicit SimulatedVehicle(VehicleOptions options);

  // Advances the simulation to `now` first, so a command acts from the next physics step.
  void handle(const Message& message, std::uint8_t fromSystem, std::uint8_t fromComponent,
              Millis now);
  // Physics (100 Hz of simulated time), the receiver's timeouts, telemetry at its rates. The
  // first call to tick or handle is simulated time 0.
  void tick(Millis now);
  std::vector<Message> takeOutbox();
  std::vector<VehicleEvent> takeEvents();
  // A SETUP_SIGNING addressed to this vehicle since the last call: the key its link signs with
  // and checks from now on (all zero with timestamp 0: signing off, as the signing spec says).
  // The link (transport/vehicle_link.h) applies it; the vehicle itself never signs.
  std::optional<SetupSigning> takeSigningSetup() { return std::exchange(m_signingSetup, {}); }

  Pose2 pose() const { return m_pose; }  // map frame
  VelocityCommand velocity() const { return m_velocity; }
  const std::vector<MissionItemInt>& mission() const { return m_receiver.mission(); }
  VehicleMode mode() const { return m_mode; }
  bool armed() const { return m_armed; }
  // ArduPilot / PX4: the autopilot's own mode (Auto, Hold, Manual); generic: from mode().
  ModeKind autopilotMode() const;
  bool failsafe() const { return m_failsafe; }
  Autopilot autopilot() const { return m_options.autopilot; }
  // How this vehicle reads a mission (its home item, its datum).
  MissionEncoding missionEncoding() const;
  // The message interval (ms of wall time) of a streamed message id; 0 when not streamed.
  Millis messageInterval(std::uint32_t messageId) const;
  double simulatedTime() const { return static_cast<double>(m_steps) * kPhysicsStep; }  // s
  // The mission index being driven to (MISSION_CURRENT's seq).
  int currentWaypoint() const;

 private:
  struct CommandResult {
    std::uint8_t result = MAV_RESULT_ACCEPTED;
    std::string reason;  // sent as STATUSTEXT when not empty
  };
  struct LastCommand {
    CommandLong command;
    std::uint8_t system = 0, component = 0;
    CommandResult result;
  };

  void advance(Millis now);
  void step();
  void trackStep();
  void brakeStep();
  void afterMove();
  void afterBrakingMove(const Pose2& before);
  void reportReached(const std::vector<std::size_t>& seqs);
  bool atRest() const { return m_velocity.v == 0.0 && m_velocity.w == 0.0; }

  void onCommand(const CommandLong& command, std::uint8_t fromSystem, std::uint8_t fromComponent);
  void onSigningSetup(const SetupSigning& setup);
  CommandResult execute(const CommandLong& command);
  // simulated_autopilot.cpp: the ArduPilot and PX4 command sets, and what they share.
  CommandResult executeArduPilot(const CommandLong& command);
  CommandResult executePx4(const CommandLong& command);
  CommandResult setAutopilotMode(ModeKind mode);
  CommandResult armForAutopilot();
  CommandResult setMessageInterval(const CommandLong& command);
  Millis defaultInterval(std::uint32_t messageId) const;
  void setDefaultStreams();
  void applyAutopilotState();
  void onGroundStationHeartbeat(const Heartbeat& heartbeat, std::uint8_t fromSystem, Millis now);
  void checkGcsFailsafe(Millis now);
  void sendAutopilotTelemetry(Millis now);
  std::string missionCompleteText() const;
  CommandResult startMission(int first);
  CommandResult pause();
  CommandResult resume();
  CommandResult stopAndHold();
  CommandResult emergencyStop();
  // Drives on from the waypoint it was heading for (after a pause, stop or emergency stop).
  CommandResult resumeFromCurrent();
  std::optional<std::string> beginReference(std::size_t first);
  std::vector<Point2> missionPath() const;
  std::uint16_t wireSeq(std::size_t pathIndex) const;
  void finish();

  void takeReceiverOutput();
  void placeForMission();
  MissionCurrent missionCurrent() const;
  void publishMissionCurrentIfChanged(Millis now);
  void sendTelemetry(Millis now);
  Heartbeat heartbeat() const;
  void record(VehicleEvent::Kind kind, std::string text, int seq = -1,
              std::uint8_t severity = MAV_SEVERITY_INFO);
  void statusText(std::uint8_t severity, const std::string& text);

  VehicleOptions m_options;
  KanayamaController m_controller;
  std::optional<ReferenceMap> m_map;
  MissionReceiver m_receiver;
  std::uint64_t m_acceptedSeen = 0;
  std::vector<Message> m_outbox;
  std::vector<VehicleEvent> m_events;

  // Simulated time: physics steps since the epoch (the first call's `now`).
  std::optional<Millis> m_epoch;
  std::int64_t m_steps = 0;
  Pose2 m_pose;
  VelocityCommand m_velocity;  // applied over the last step
  // Until the first accepted mission or start: its position and/or heading are still to be set
  // from the mission (VehicleOptions::initialPose).
  bool m_placePosition = false, m_placeHeading = false;
  VehicleMode m_mode = VehicleMode::Idle;
  bool m_armed = false;

  // The mission being driven (map frame) and its acceptance radii; set by a start.
  bool m_started = false;
  std::vector<Point2> m_active;
  std::vector<double> m_tolerance;
  // Driving: the reference in use (from the step m_referenceStart), or none yet: then the robot
  // brakes to rest and a reference from m_pendingFirst starts there.
  bool m_tracking = false;
  std::size_t m_pendingFirst = 0;
  // Not started: the waypoint the next start drives from (ArduPilot's DO_SET_MISSION_CURRENT).
  std::size_t m_startFrom = 0;
  MissionReference m_reference;
  WaypointProgress m_progress;
  std::int64_t m_referenceStart = 0;
  // Paused off a reference: the waypoints the robot brakes past still count (m_progress).
  bool m_brakingOnReference = false;
  double m_braked = 0.0;  // m since the pause

  Millis m_nextHeartbeat = 0, m_nextPose = 0, m_nextMissionCurrent = 0;
  // ArduPilot / PX4: the mode the autopilot is in, the streams' intervals and next times.
  ModeKind m_autopilotMode = ModeKind::Manual;
  struct Stream {
    std::uint32_t id = 0;
    Millis interval = 0;  // 0: off
    Millis next = 0;
  };
  std::vector<Stream> m_streams;
  Millis m_wallNow = 0;  // the latest handle / tick time
  std::optional<LocalTangentPlane> m_plane;
  // The GCS-loss failsafe: the last ground-station heartbeat (wall ms), whether it triggered.
  std::optional<Millis> m_lastGcsHeartbeat;
  bool m_failsafe = false;
  std::optional<MissionCurrent> m_lastMissionCurrent;
  std::optional<LastCommand> m_lastCommand;
  std::optional<SetupSigning> m_signingSetup;
};

}  // namespace bd::mav
