// SPDX-License-Identifier: MIT
#include "planner/link/messages.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>

#include "planner/link/crc.h"
#include "tests/planner/link/link_test_samples.h"

namespace bd::mav {
namespace {

// The subset as the XML defines it (message_definitions/v1.0/common.xml, minimal.xml): fields in
// the XML's order, written here independently of messages.cpp.
struct XmlField {
  std::string type;  // base type, e.g. "uint16_t", "char"
  std::string name;
  int arrayLength = 0;  // 0: not an array
  bool extension = false;
};
struct XmlMessage {
  std::uint32_t id;
  std::string name;
  std::vector<XmlField> fields;
};

XmlField ext(std::string type, std::string name) {
  return {std::move(type), std::move(name), 0, true};
}

std::vector<XmlMessage> xmlSubset() {
  return {
      {0,
       "HEARTBEAT",
       {{"uint8_t", "type"},
        {"uint8_t", "autopilot"},
        {"uint8_t", "base_mode"},
        {"uint32_t", "custom_mode"},
        {"uint8_t", "system_status"},
        {"uint8_t", "mavlink_version"}}},
      {30,
       "ATTITUDE",
       {{"uint32_t", "time_boot_ms"},
        {"float", "roll"},
        {"float", "pitch"},
        {"float", "yaw"},
        {"float", "rollspeed"},
        {"float", "pitchspeed"},
        {"float", "yawspeed"}}},
      {32,
       "LOCAL_POSITION_NED",
       {{"uint32_t", "time_boot_ms"},
        {"float", "x"},
        {"float", "y"},
        {"float", "z"},
        {"float", "vx"},
        {"float", "vy"},
        {"float", "vz"}}},
      {33,
       "GLOBAL_POSITION_INT",
       {{"uint32_t", "time_boot_ms"},
        {"int32_t", "lat"},
        {"int32_t", "lon"},
        {"int32_t", "alt"},
        {"int32_t", "relative_alt"},
        {"int16_t", "vx"},
        {"int16_t", "vy"},
        {"int16_t", "vz"},
        {"uint16_t", "hdg"}}},
      {40,
       "MISSION_REQUEST",
       {{"uint8_t", "target_system"},
        {"uint8_t", "target_component"},
        {"uint16_t", "seq"},
        ext("uint8_t", "mission_type")}},
      {42,
       "MISSION_CURRENT",
       {{"uint16_t", "seq"},
        ext("uint16_t", "total"),
        ext("uint8_t", "mission_state"),
        ext("uint8_t", "mission_mode"),
        ext("uint32_t", "mission_id"),
        ext("uint32_t", "fence_id"),
        ext("uint32_t", "rally_points_id")}},
      {43,
       "MISSION_REQUEST_LIST",
       {{"uint8_t", "target_system"},
        {"uint8_t", "target_component"},
        ext("uint8_t", "mission_type")}},
      {44,
       "MISSION_COUNT",
       {{"uint8_t", "target_system"},
        {"uint8_t", "target_component"},
        {"uint16_t", "count"},
        ext("uint8_t", "mission_type"),
        ext("uint32_t", "opaque_id")}},
      {45,
       "MISSION_CLEAR_ALL",
       {{"uint8_t", "target_system"},
        {"uint8_t", "target_component"},
        ext("uint8_t", "mission_type")}},
      {46, "MISSION_ITEM_REACHED", {{"uint16_t", "seq"}}},
      {47,
       "MISSION_ACK",
       {{"uint8_t", "target_system"},
        {"uint8_t", "target_component"},
        {"uint8_t", "type"},
        ext("uint8_t", "mission_type"),
        ext("uint32_t", "opaque_id")}},
      {51,
       "MISSION_REQUEST_INT",
       {{"uint8_t", "target_system"},
        {"uint8_t", "target_component"},
        {"uint16_t", "seq"},
        ext("uint8_t", "mission_type")}},
      {73,
       "MISSION_ITEM_INT",
       {{"uint8_t", "target_system"},
        {"uint8_t", "target_component"},
        {"uint16_t", "seq"},
        {"uint8_t", "frame"},
        {"uint16_t", "command"},
        {"uint8_t", "current"},
        {"uint8_t", "autocontinue"},
        {"float", "param1"},
        {"float", "param2"},
        {"float", "param3"},
        {"float", "param4"},
        {"int32_t", "x"},
        {"int32_t", "y"},
        {"float", "z"},
        ext("uint8_t", "mission_type")}},
      {76,
       "COMMAND_LONG",
       {{"uint8_t", "target_system"},
        {"uint8_t", "target_component"},
        {"uint16_t", "command"},
        {"uint8_t", "confirmation"},
        {"float", "param1"},
        {"float", "param2"},
        {"float", "param3"},
        {"float", "param4"},
        {"float", "param5"},
        {"float", "param6"},
        {"float", "param7"}}},
      {77,
       "COMMAND_ACK",
       {{"uint16_t", "command"},
        {"uint8_t", "result"},
        ext("uint8_t", "progress"),
        ext("int32_t", "result_param2"),
        ext("uint8_t", "target_system"),
        ext("uint8_t", "target_component")}},
      {253,
       "STATUSTEXT",
       {{"uint8_t", "severity"},
        {"char", "text", 50},
        ext("uint16_t", "id"),
        ext("uint8_t", "chunk_seq")}},
      {256,
       "SETUP_SIGNING",
       {{"uint8_t", "target_system"},
        {"uint8_t", "target_component"},
        {"uint8_t", "secret_key", 32},
        {"uint64_t", "initial_timestamp"}}},
      {331,
       "ODOMETRY",
       {{"uint64_t", "time_usec"},
        {"uint8_t", "frame_id"},
        {"uint8_t", "child_frame_id"},
        {"float", "x"},
        {"float", "y"},
        {"float", "z"},
        {"float", "q", 4},
        {"float", "vx"},
        {"float", "vy"},
        {"float", "vz"},
        {"float", "rollspeed"},
        {"float", "pitchspeed"},
        {"float", "yawspeed"},
        {"float", "pose_covariance", 21},
        {"float", "velocity_covariance", 21},
        ext("uint8_t", "reset_counter"),
        ext("uint8_t", "estimator_type"),
        ext("int8_t", "quality")}},
  };
}

int typeSize(const std::string& type) {
  static const std::map<std::string, int> sizes{{"char", 1},     {"uint8_t", 1}, {"int8_t", 1},
                                                {"uint16_t", 2}, {"int16_t", 2}, {"uint32_t", 4},
                                                {"int32_t", 4},  {"float", 4},   {"uint64_t", 8},
                                                {"int64_t", 8},  {"double", 8}};
  return sizes.at(type);
}

// The base fields in wire order: sorted by type size, largest first, stable.
std::vector<XmlField> wireOrderBase(const XmlMessage& m) {
  std::vector<XmlField> base;
  std::copy_if(m.fields.begin(), m.fields.end(), std::back_inserter(base),
               [](const XmlField& f) { return !f.extension; });
  std::stable_sort(base.begin(), base.end(), [](const XmlField& a, const XmlField& b) {
    return typeSize(a.type) > typeSize(b.type);
  });
  return base;
}

// The MAVLink generator's CRC_EXTRA (pymavlink mavparse.message_checksum).
std::uint8_t crcExtraOf(const XmlMessage& m) {
  std::uint16_t crc = crcX25(m.name + " ");
  for (const XmlField& f : wireOrderBase(m)) {
    crc = crcX25(f.type + " ", crc);
    crc = crcX25(f.name + " ", crc);
    if (f.arrayLength > 0)
      crc = crcAccumulate(static_cast<std::uint8_t>(f.arrayLength), crc);
  }
  return static_cast<std::uint8_t>((crc & 0xFF) ^ (crc >> 8));
}

int lengthOf(const XmlMessage& m, bool withExtensions) {
  int length = 0;
  for (const XmlField& f : m.fields)
    if (withExtensions || !f.extension)
      length += typeSize(f.type) * std::max(1, f.arrayLength);
  return length;
}

TEST(MavMessages, TableMatchesCrcExtraAndLengthsRecomputedFromTheXmlFields) {
  const std::vector<XmlMessage> xml = xmlSubset();
  ASSERT_EQ(messageInfos().size(), xml.size());
  for (std::size_t i = 0; i < xml.size(); ++i) {
    const MessageInfo& info = messageInfos()[i];
    SCOPED_TRACE(xml[i].name);
    EXPECT_EQ(info.id, xml[i].id);
    EXPECT_EQ(std::string(info.name), xml[i].name);
    EXPECT_EQ(info.crcExtra, crcExtraOf(xml[i]));
    EXPECT_EQ(info.minLength, lengthOf(xml[i], false));
    EXPECT_EQ(info.maxLength, lengthOf(xml[i], true));
  }
}

TEST(MavMessages, KnownCrcExtraOfTheMavlinkDocumentation) {
  // HEARTBEAT's CRC_EXTRA of 50 is the example the MAVLink serialization guide works through.
  EXPECT_EQ(crcExtraOf(xmlSubset()[0]), 50);
}

TEST(MavMessages, IdsNamesAndLookup) {
  for (const Message& m : testing::sampleMessages()) {
    const MessageInfo* info = findMessageInfo(messageId(m));
    ASSERT_NE(info, nullptr);
    EXPECT_STREQ(info->name, messageName(m));
  }
  EXPECT_EQ(findMessageInfo(39), nullptr);  // MISSION_ITEM: not in the subset
  EXPECT_EQ(messageId(Message{Odometry{}}), 331u);
}

TEST(MavMessages, PackedPayloadHasTheFullLengthAndRoundTrips) {
  for (const Message& m : testing::sampleMessages()) {
    SCOPED_TRACE(messageName(m));
    const std::vector<std::uint8_t> payload = packPayload(m);
    EXPECT_EQ(payload.size(), findMessageInfo(messageId(m))->maxLength);
    const std::optional<Message> back = unpackPayload(messageId(m), payload);
    ASSERT_TRUE(back.has_value());
    EXPECT_TRUE(*back == m);
  }
}

template <class T>
void putLe(std::vector<std::uint8_t>& out, T value) {
  for (std::size_t i = 0; i < sizeof(T); ++i)
    out.push_back(static_cast<std::uint8_t>(static_cast<std::uint64_t>(value) >> (8 * i)));
}
void putFloat(std::vector<std::uint8_t>& out, float value) {
  putLe(out, std::bit_cast<std::uint32_t>(value));
}

TEST(MavMessages, MissionItemIntWireOrderByteForByte) {
  const MissionItemInt m = testing::sampleMissionItem();
  std::vector<std::uint8_t> expected;  // floats and int32 first, then uint16, then uint8, then ext
  for (float p : {m.param1, m.param2, m.param3, m.param4})
    putFloat(expected, p);
  putLe(expected, static_cast<std::uint32_t>(m.x));
  putLe(expected, static_cast<std::uint32_t>(m.y));
  putFloat(expected, m.z);
  putLe(expected, m.seq);
  putLe(expected, m.command);
  for (std::uint8_t b :
       {m.targetSystem, m.targetComponent, m.frame, m.current, m.autocontinue, m.missionType})
    expected.push_back(b);
  EXPECT_EQ(packPayload(m), expected);
}

TEST(MavMessages, CommandAckExtensionsFollowTheBaseFieldsInXmlOrder) {
  const CommandAck m{MAV_CMD_MISSION_START, MAV_RESULT_DENIED, 9, -2, 255, 190};
  std::vector<std::uint8_t> expected;
  putLe(expected, m.command);
  expected.push_back(m.result);
  expected.push_back(m.progress);
  putLe(expected, static_cast<std::uint32_t>(m.resultParam2));
  expected.push_back(m.targetSystem);
  expected.push_back(m.targetComponent);
  EXPECT_EQ(packPayload(m), expected);
}

TEST(MavMessages, ShortPayloadsDecodeWithZeroedMissingFields) {
  for (const Message& m : testing::sampleMessages()) {
    SCOPED_TRACE(messageName(m));
    const std::vector<std::uint8_t> full = packPayload(m);
    const MessageInfo* info = findMessageInfo(messageId(m));
    // A MAVLink 1 style payload (base fields only): the extensions come back as zero.
    const auto base = unpackPayload(info->id, std::span(full).first(info->minLength));
    ASSERT_TRUE(base.has_value());
    std::vector<std::uint8_t> zeroExtended(full.begin(), full.begin() + info->minLength);
    zeroExtended.resize(info->maxLength, 0);
    EXPECT_EQ(packPayload(*base), zeroExtended);
    // An empty payload is all zeros.
    const auto empty = unpackPayload(info->id, {});
    ASSERT_TRUE(empty.has_value());
    EXPECT_EQ(packPayload(*empty), std::vector<std::uint8_t>(info->maxLength, 0));
  }
}

TEST(MavMessages, TooLongPayloadOrUnknownIdIsRejected) {
  const std::vector<std::uint8_t> payload(3, 1);
  EXPECT_FALSE(unpackPayload(46, payload).has_value());  // MISSION_ITEM_REACHED holds 2 bytes
  EXPECT_TRUE(unpackPayload(46, std::span(payload).first(2)).has_value());
  EXPECT_FALSE(unpackPayload(0x123456, std::span(payload).first(1)).has_value());
}

TEST(MavMessages, StatusTextFillsFiftyBytesWithoutTerminator) {
  const std::string fifty(50, 'x');
  const StatusText full{MAV_SEVERITY_INFO, fifty, 0, 0};
  const auto back = unpackPayload(253, packPayload(full));
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(std::get<StatusText>(*back).text, fifty);
  const StatusText tooLong{MAV_SEVERITY_INFO, fifty + "yz", 0, 0};
  EXPECT_EQ(packPayload(tooLong), packPayload(full));  // cut to the field's 50 bytes
}

}  // namespace
}  // namespace bd::mav
