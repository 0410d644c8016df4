// SPDX-License-Identifier: MIT
// One message of every type of the subset with non-trivial values in every field, extensions
// included (floats chosen exactly representable, so that every implementation prints them alike).
#pragma once

#include <vector>

#include "planner/link/messages.h"

namespace bd::mav::testing {

inline Odometry sampleOdometry() {
  Odometry o;
  o.timeUsec = 0x0123456789ABCDEFull;
  o.frameId = MAV_FRAME_LOCAL_NED;
  o.childFrameId = 12;
  o.x = 1.5f, o.y = -2.25f, o.z = 0.125f;
  o.q = {0.5f, -0.5f, 0.25f, -0.75f};
  o.vx = 3.0f, o.vy = -4.5f, o.vz = 0.0625f;
  o.rollspeed = 0.25f, o.pitchspeed = -0.375f, o.yawspeed = 1.125f;
  for (int i = 0; i < 21; ++i) {
    o.poseCovariance[i] = 0.5f * static_cast<float>(i + 1);
    o.velocityCovariance[i] = -0.25f * static_cast<float>(i + 2);
  }
  o.resetCounter = 7;
  o.estimatorType = 5;
  o.quality = -1;
  return o;
}

inline SetupSigning sampleSetupSigning() {
  SetupSigning s;
  s.targetSystem = 1, s.targetComponent = 1;
  for (int i = 0; i < 32; ++i)
    s.secretKey[i] = static_cast<std::uint8_t>(7 * i + 3);
  s.initialTimestamp = 0x0000123456789ABCull;
  return s;
}

inline MissionItemInt sampleMissionItem() {
  MissionItemInt m;
  m.targetSystem = 1, m.targetComponent = 1, m.seq = 513;
  m.frame = MAV_FRAME_LOCAL_NED, m.command = MAV_CMD_NAV_WAYPOINT;
  m.current = 1, m.autocontinue = 1;
  m.param1 = 0.5f, m.param2 = 0.25f, m.param3 = -1.0f, m.param4 = 3.14159274f;
  m.x = 123456789, m.y = -98765432, m.z = -0.5f;
  m.missionType = 2;
  return m;
}

inline std::vector<Message> sampleMessages() {
  return {
      Heartbeat{0xDEADBEEF, MAV_TYPE_GROUND_ROVER, MAV_AUTOPILOT_GENERIC, 0x81, MAV_STATE_ACTIVE,
                3},
      Attitude{987654, 0.015625f, -0.03125f, -2.5f, 0.125f, -0.0625f, 1.75f},
      LocalPositionNed{123456, 1.5f, -2.75f, 0.125f, 0.5f, -0.25f, 4.0f},
      GlobalPositionInt{4242, 481371540, -1157612400, 519000, -1250, -321, 1234, -7, 35999},
      MissionRequest{1, 190, 0xBEEF, 1},
      MissionCurrent{17, 1000, 3, 1, 0x11223344, 0x55667788, 0x99AABBCC},
      MissionRequestList{1, 1, 2},
      MissionCount{1, 1, 1000, 1, 0xCAFEBABE},
      MissionClearAll{1, 1, 255},
      MissionItemReached{65535},
      MissionAck{255, 190, MAV_MISSION_NO_SPACE, 2, 0x01020304},
      MissionRequestInt{255, 190, 999, 1},
      sampleMissionItem(),
      CommandLong{1, 1, MAV_CMD_COMPONENT_ARM_DISARM, 2, 0.0f, 21196.0f, -1.5f, 2.5f, 1e-3f,
                  -123.25f, 65536.0f},
      CommandAck{MAV_CMD_MISSION_START, MAV_RESULT_IN_PROGRESS, 42, -123456, 255, 190},
      StatusText{MAV_SEVERITY_WARNING, "Mission item 12 reached; holding 0.5 m off goal", 513, 3},
      sampleSetupSigning(),
      sampleOdometry(),
  };
}

}  // namespace bd::mav::testing
