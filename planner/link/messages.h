// SPDX-License-Identifier: MIT
// The MAVLink 2 messages the robot link speaks (the subset in PROTOCOL.md), as plain value types.
// Ids, field types, wire order and CRC_EXTRA come from the official definitions (mavlink/mavlink
// message_definitions/v1.0/minimal.xml and common.xml); messages.cpp packs and unpacks them in
// wire order (base fields sorted by type size, largest first, then the extension fields in the
// XML's order) and tests/planner/link checks every id, length and CRC_EXTRA against an
// independent implementation (node-mavlink).
//
// Checked field by field (id, type, name, order, array length, extension or not) against
// mavlink/mavlink message_definitions/v1.0/common.xml and minimal.xml: every base field matches;
// the newer extensions (MISSION_CURRENT total..rally_points_id, MISSION_COUNT / MISSION_ACK
// opaque_id, ODOMETRY quality) are later than the stored XML and were checked against the
// generated mavlink/c_library_v2 headers and node-mavlink's mavlink-mappings (1.0.21-20250824).
//
// Member order here is for reading, not the wire order. Extension fields are members like any
// other; a MAVLink 1 or older MAVLink 2 sender leaves them out and they decode as zero.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

namespace bd::mav {

// Enum values used by the link (common.xml / minimal.xml).
enum MavFrame : std::uint8_t {
  MAV_FRAME_GLOBAL = 0,
  MAV_FRAME_LOCAL_NED = 1,
  MAV_FRAME_MISSION = 2,
  MAV_FRAME_GLOBAL_RELATIVE_ALT = 3,
  MAV_FRAME_LOCAL_ENU = 4,
  MAV_FRAME_GLOBAL_INT = 5,
  MAV_FRAME_GLOBAL_RELATIVE_ALT_INT = 6,
  MAV_FRAME_GLOBAL_TERRAIN_ALT = 10,
  MAV_FRAME_GLOBAL_TERRAIN_ALT_INT = 11,
};
enum MavMissionType : std::uint8_t { MAV_MISSION_TYPE_MISSION = 0, MAV_MISSION_TYPE_ALL = 255 };
enum MavMissionResult : std::uint8_t {
  MAV_MISSION_ACCEPTED = 0,
  MAV_MISSION_ERROR = 1,
  MAV_MISSION_UNSUPPORTED_FRAME = 2,
  MAV_MISSION_UNSUPPORTED = 3,
  MAV_MISSION_NO_SPACE = 4,
  MAV_MISSION_INVALID = 5,
  MAV_MISSION_INVALID_PARAM1 = 6,
  MAV_MISSION_INVALID_PARAM2 = 7,
  MAV_MISSION_INVALID_PARAM3 = 8,
  MAV_MISSION_INVALID_PARAM4 = 9,
  MAV_MISSION_INVALID_PARAM5_X = 10,
  MAV_MISSION_INVALID_PARAM6_Y = 11,
  MAV_MISSION_INVALID_PARAM7 = 12,
  MAV_MISSION_INVALID_SEQUENCE = 13,
  MAV_MISSION_DENIED = 14,
  MAV_MISSION_OPERATION_CANCELLED = 15,
};
enum MavCmd : std::uint16_t {
  MAV_CMD_NAV_WAYPOINT = 16,
  MAV_CMD_DO_SET_MODE = 176,
  MAV_CMD_DO_PAUSE_CONTINUE = 193,
  MAV_CMD_MISSION_START = 300,
  MAV_CMD_COMPONENT_ARM_DISARM = 400,
  MAV_CMD_DO_SET_MISSION_CURRENT = 224,
  MAV_CMD_SET_MESSAGE_INTERVAL = 511,
  MAV_CMD_REQUEST_MESSAGE = 512,
};
// HEARTBEAT.base_mode bits (MAV_MODE_FLAG).
enum MavModeFlag : std::uint8_t {
  MAV_MODE_FLAG_CUSTOM_MODE_ENABLED = 1,
  MAV_MODE_FLAG_TEST_ENABLED = 2,
  MAV_MODE_FLAG_AUTO_ENABLED = 4,
  MAV_MODE_FLAG_GUIDED_ENABLED = 8,
  MAV_MODE_FLAG_STABILIZE_ENABLED = 16,
  MAV_MODE_FLAG_HIL_ENABLED = 32,
  MAV_MODE_FLAG_MANUAL_INPUT_ENABLED = 64,
  MAV_MODE_FLAG_SAFETY_ARMED = 128,
};
enum MavResult : std::uint8_t {
  MAV_RESULT_ACCEPTED = 0,
  MAV_RESULT_TEMPORARILY_REJECTED = 1,
  MAV_RESULT_DENIED = 2,
  MAV_RESULT_UNSUPPORTED = 3,
  MAV_RESULT_FAILED = 4,
  MAV_RESULT_IN_PROGRESS = 5,
  MAV_RESULT_CANCELLED = 6,
};
enum MavType : std::uint8_t {
  MAV_TYPE_GENERIC = 0,
  MAV_TYPE_GCS = 6,
  MAV_TYPE_GROUND_ROVER = 10,
  MAV_TYPE_SURFACE_BOAT = 11,
  MAV_TYPE_ANTENNA_TRACKER = 5,
  MAV_TYPE_GIMBAL = 26,
  MAV_TYPE_ONBOARD_CONTROLLER = 18,
  MAV_TYPE_CAMERA = 30,
};
enum MavAutopilot : std::uint8_t {
  MAV_AUTOPILOT_GENERIC = 0,
  MAV_AUTOPILOT_ARDUPILOTMEGA = 3,
  MAV_AUTOPILOT_INVALID = 8,
  MAV_AUTOPILOT_PX4 = 12,
};
enum MavState : std::uint8_t {
  MAV_STATE_UNINIT = 0,
  MAV_STATE_BOOT = 1,
  MAV_STATE_CALIBRATING = 2,
  MAV_STATE_STANDBY = 3,
  MAV_STATE_ACTIVE = 4,
  MAV_STATE_CRITICAL = 5,
  MAV_STATE_EMERGENCY = 6,
};
enum MavSeverity : std::uint8_t {
  MAV_SEVERITY_EMERGENCY = 0,
  MAV_SEVERITY_ALERT = 1,
  MAV_SEVERITY_CRITICAL = 2,
  MAV_SEVERITY_ERROR = 3,
  MAV_SEVERITY_WARNING = 4,
  MAV_SEVERITY_NOTICE = 5,
  MAV_SEVERITY_INFO = 6,
  MAV_SEVERITY_DEBUG = 7,
};
// The force-disarm magic number of MAV_CMD_COMPONENT_ARM_DISARM's param2 (emergency stop).
inline constexpr float kForceDisarmMagic = 21196.0f;

struct Heartbeat {  // HEARTBEAT (0), minimal.xml
  std::uint32_t customMode = 0;
  std::uint8_t type = 0;
  std::uint8_t autopilot = 0;
  std::uint8_t baseMode = 0;
  std::uint8_t systemStatus = 0;
  std::uint8_t mavlinkVersion = 3;
  friend bool operator==(const Heartbeat&, const Heartbeat&) = default;
};

struct Attitude {  // ATTITUDE (30)
  std::uint32_t timeBootMs = 0;
  float roll = 0, pitch = 0, yaw = 0;                 // rad; yaw from north towards east
  float rollspeed = 0, pitchspeed = 0, yawspeed = 0;  // rad/s
  friend bool operator==(const Attitude&, const Attitude&) = default;
};

struct LocalPositionNed {  // LOCAL_POSITION_NED (32)
  std::uint32_t timeBootMs = 0;
  float x = 0, y = 0, z = 0;     // m
  float vx = 0, vy = 0, vz = 0;  // m/s
  friend bool operator==(const LocalPositionNed&, const LocalPositionNed&) = default;
};

struct GlobalPositionInt {  // GLOBAL_POSITION_INT (33)
  std::uint32_t timeBootMs = 0;
  std::int32_t lat = 0, lon = 0;  // degE7
  std::int32_t alt = 0;           // mm above mean sea level
  std::int32_t relativeAlt = 0;   // mm above home
  std::int16_t vx = 0, vy = 0, vz = 0;  // cm/s north, east, down
  std::uint16_t hdg = 65535;            // cdeg, 0..35999; 65535 unknown
  friend bool operator==(const GlobalPositionInt&, const GlobalPositionInt&) = default;
};

struct MissionRequest {  // MISSION_REQUEST (40), deprecated but still sent by some vehicles
  std::uint8_t targetSystem = 0;
  std::uint8_t targetComponent = 0;
  std::uint16_t seq = 0;
  std::uint8_t missionType = MAV_MISSION_TYPE_MISSION;  // extension
  friend bool operator==(const MissionRequest&, const MissionRequest&) = default;
};

struct MissionCurrent {  // MISSION_CURRENT (42)
  std::uint16_t seq = 0;
  std::uint16_t total = 0;          // extension
  std::uint8_t missionState = 0;    // extension, MISSION_STATE
  std::uint8_t missionMode = 0;     // extension
  std::uint32_t missionId = 0;      // extension
  std::uint32_t fenceId = 0;        // extension
  std::uint32_t rallyPointsId = 0;  // extension
  friend bool operator==(const MissionCurrent&, const MissionCurrent&) = default;
};

struct MissionRequestList {  // MISSION_REQUEST_LIST (43)
  std::uint8_t targetSystem = 0;
  std::uint8_t targetComponent = 0;
  std::uint8_t missionType = MAV_MISSION_TYPE_MISSION;  // extension
  friend bool operator==(const MissionRequestList&, const MissionRequestList&) = default;
};

struct MissionCount {  // MISSION_COUNT (44)
  std::uint8_t targetSystem = 0;
  std::uint8_t targetComponent = 0;
  std::uint16_t count = 0;
  std::uint8_t missionType = MAV_MISSION_TYPE_MISSION;  // extension
  std::uint32_t opaqueId = 0;                           // extension
  friend bool operator==(const MissionCount&, const MissionCount&) = default;
};

struct MissionClearAll {  // MISSION_CLEAR_ALL (45)
  std::uint8_t targetSystem = 0;
  std::uint8_t targetComponent = 0;
  std::uint8_t missionType = MAV_MISSION_TYPE_MISSION;  // extension
  friend bool operator==(const MissionClearAll&, const MissionClearAll&) = default;
};

struct MissionItemReached {  // MISSION_ITEM_REACHED (46)
  std::uint16_t seq = 0;
  friend bool operator==(const MissionItemReached&, const MissionItemReached&) = default;
};

struct MissionAck {  // MISSION_ACK (47)
  std::uint8_t targetSystem = 0;
  std::uint8_t targetComponent = 0;
  std::uint8_t type = MAV_MISSION_ACCEPTED;             // MAV_MISSION_RESULT
  std::uint8_t missionType = MAV_MISSION_TYPE_MISSION;  // extension
  std::uint32_t opaqueId = 0;                           // extension
  friend bool operator==(const MissionAck&, const MissionAck&) = default;
};

struct MissionRequestInt {  // MISSION_REQUEST_INT (51)
  std::uint8_t targetSystem = 0;
  std::uint8_t targetComponent = 0;
  std::uint16_t seq = 0;
  std::uint8_t missionType = MAV_MISSION_TYPE_MISSION;  // extension
  friend bool operator==(const MissionRequestInt&, const MissionRequestInt&) = default;
};

struct MissionItemInt {  // MISSION_ITEM_INT (73)
  std::uint8_t targetSystem = 0;
  std::uint8_t targetComponent = 0;
  std::uint16_t seq = 0;
  std::uint8_t frame = MAV_FRAME_LOCAL_NED;
  std::uint16_t command = MAV_CMD_NAV_WAYPOINT;
  std::uint8_t current = 0;
  std::uint8_t autocontinue = 1;
  float param1 = 0, param2 = 0, param3 = 0, param4 = 0;
  std::int32_t x = 0;  // local frames: metres * 1e4; global frames: latitude degE7
  std::int32_t y = 0;  // global frames: longitude degE7
  float z = 0;
  std::uint8_t missionType = MAV_MISSION_TYPE_MISSION;  // extension
  friend bool operator==(const MissionItemInt&, const MissionItemInt&) = default;
};

struct CommandLong {  // COMMAND_LONG (76)
  std::uint8_t targetSystem = 0;
  std::uint8_t targetComponent = 0;
  std::uint16_t command = 0;
  std::uint8_t confirmation = 0;
  float param1 = 0, param2 = 0, param3 = 0, param4 = 0, param5 = 0, param6 = 0, param7 = 0;
  friend bool operator==(const CommandLong&, const CommandLong&) = default;
};

struct CommandAck {  // COMMAND_ACK (77)
  std::uint16_t command = 0;
  std::uint8_t result = MAV_RESULT_ACCEPTED;
  std::uint8_t progress = 0;         // extension
  std::int32_t resultParam2 = 0;     // extension
  std::uint8_t targetSystem = 0;     // extension
  std::uint8_t targetComponent = 0;  // extension
  friend bool operator==(const CommandAck&, const CommandAck&) = default;
};

struct SetupSigning {  // SETUP_SIGNING (256): the key in clear text, for a trusted link only
  std::uint8_t targetSystem = 0;
  std::uint8_t targetComponent = 0;
  std::array<std::uint8_t, 32> secretKey{};  // all zero with initialTimestamp 0: signing off
  std::uint64_t initialTimestamp = 0;        // 10 us units since 2015-01-01 UTC
  friend bool operator==(const SetupSigning&, const SetupSigning&) = default;
};
// The signing guide's "signing off": an all-zero key with initial timestamp 0.
inline bool turnsSigningOff(const SetupSigning& setup) {
  if (setup.initialTimestamp != 0)
    return false;
  for (std::uint8_t b : setup.secretKey)
    if (b != 0)
      return false;
  return true;
}

struct StatusText {  // STATUSTEXT (253)
  std::uint8_t severity = MAV_SEVERITY_INFO;
  std::string text;      // at most 50 bytes on the wire (not NUL-terminated when it fills them)
  std::uint16_t id = 0;  // extension
  std::uint8_t chunkSeq = 0;  // extension
  friend bool operator==(const StatusText&, const StatusText&) = default;
};

struct Odometry {  // ODOMETRY (331)
  std::uint64_t timeUsec = 0;
  std::uint8_t frameId = MAV_FRAME_LOCAL_NED;
  std::uint8_t childFrameId = 0;
  float x = 0, y = 0, z = 0;
  std::array<float, 4> q{1, 0, 0, 0};  // w, x, y, z
  float vx = 0, vy = 0, vz = 0;
  float rollspeed = 0, pitchspeed = 0, yawspeed = 0;
  std::array<float, 21> poseCovariance{};
  std::array<float, 21> velocityCovariance{};
  std::uint8_t resetCounter = 0;   // extension
  std::uint8_t estimatorType = 0;  // extension
  std::int8_t quality = 0;         // extension
  friend bool operator==(const Odometry&, const Odometry&) = default;
};

using Message =
    std::variant<Heartbeat, Attitude, LocalPositionNed, GlobalPositionInt, MissionRequest, MissionCurrent, MissionRequestList,
                 MissionCount, MissionClearAll, MissionItemReached, MissionAck, MissionRequestInt,
                 MissionItemInt, CommandLong, CommandAck, StatusText, SetupSigning, Odometry>;

// What the codec needs to know of one message id.
struct MessageInfo {
  std::uint32_t id = 0;
  const char* name = "";  // as in the XML, e.g. "MISSION_ITEM_INT"
  std::uint8_t crcExtra = 0;
  std::uint8_t minLength = 0;  // base fields only (a MAVLink 1 frame's length)
  std::uint8_t maxLength = 0;  // with the extension fields
};

// Every message of the subset, in id order.
std::span<const MessageInfo> messageInfos();
// nullptr for an id outside the subset.
const MessageInfo* findMessageInfo(std::uint32_t id);

std::uint32_t messageId(const Message& message);
const char* messageName(const Message& message);

// The payload in wire order, full length (MAVLink 2 truncation of trailing zeros is the frame
// encoder's job).
std::vector<std::uint8_t> packPayload(const Message& message);
// Unpacks a payload of any length up to the message's maxLength (shorter: the missing bytes are
// zero, as MAVLink 2 truncation and MAVLink 1 senders require); nullopt for an id outside the
// subset or a payload longer than maxLength.
std::optional<Message> unpackPayload(std::uint32_t id, std::span<const std::uint8_t> payload);

}  // namespace bd::mav
