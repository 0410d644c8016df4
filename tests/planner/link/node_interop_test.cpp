// SPDX-License-Identifier: MIT
// Interoperability with an independent MAVLink implementation, node-mavlink (pinned by
// tests/interop/package-lock.json, installed into build/node by scripts/install-deps.sh): the
// registry, frames in both directions field by field, the real captures the package ships, and
// signed frames both ways (node-mavlink's MavLinkProtocolV2.sign and MavLinkPacketSignature).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "planner/link/autopilot.h"
#include "planner/link/frame_codec.h"
#include "planner/link/mission_actions.h"
#include "tests/planner/link/link_test_samples.h"
#include "tests/planner/link/signing_test_support.h"
#include "tests/support/build_tree.h"

namespace bd::mav {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Bytes = std::vector<std::uint8_t>;

const fs::path kNodeDir = test::nodeDir();
const fs::path kScripts = fs::path(test::sourceDir()) / "tests" / "interop";
const fs::path kExamples = kNodeDir / "node_modules" / "node-mavlink" / "examples";

std::string quoted(const fs::path& p) {
  std::string text(1, '\'');  // built in steps: GCC 12 warns (-Wrestrict) on "'" + s + "'"
  text += p.string();
  text += '\'';
  return text;
}

// Runs one interop script with node; its standard output, or a failure that says what is missing.
::testing::AssertionResult runNode(const std::string& script, const std::string& args,
                                   std::string& output) {
  if (std::system("command -v node > /dev/null 2>&1") != 0)
    return ::testing::AssertionFailure() << "node is not installed: run scripts/install-deps.sh";
  if (!fs::exists(kNodeDir / "node_modules" / "node-mavlink" / "package.json"))
    return ::testing::AssertionFailure()
           << "node-mavlink is missing in " << kNodeDir << ": run scripts/install-deps.sh";
  const std::string command =
      "BULLDOZER_NODE_DIR=" + quoted(kNodeDir) + " node " + quoted(kScripts / script) + " " + args;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr)
    return ::testing::AssertionFailure() << "cannot run " << command;
  std::array<char, 4096> chunk;
  output.clear();
  for (std::size_t n; (n = fread(chunk.data(), 1, chunk.size(), pipe)) > 0;)
    output.append(chunk.data(), n);
  if (const int status = pclose(pipe); status != 0)
    return ::testing::AssertionFailure() << command << " failed with status " << status;
  return ::testing::AssertionSuccess();
}

json runNodeJson(const std::string& script, const std::string& args) {
  std::string output;
  EXPECT_TRUE(runNode(script, args, output));
  return output.empty() ? json() : json::parse(output);
}

Bytes readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), {});
}

void writeFile(const fs::path& path, std::span<const std::uint8_t> bytes) {
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
}

// Named after the process too: two checkouts may run these tests at once on one machine.
fs::path tempPath(const std::string& name) {
  return fs::path(::testing::TempDir()) / (std::to_string(getpid()) + "_" + name);
}

template <class T, std::size_t N>
json array(const std::array<T, N>& values) {
  return json(std::vector<T>(values.begin(), values.end()));
}

// The fields of a message keyed by their XML names; 64-bit integers as decimal strings, as the
// scripts print them.
json fields(const Heartbeat& m) {
  return {{"custom_mode", m.customMode},     {"type", m.type},
          {"autopilot", m.autopilot},        {"base_mode", m.baseMode},
          {"system_status", m.systemStatus}, {"mavlink_version", m.mavlinkVersion}};
}
json fields(const Attitude& m) {
  return {{"time_boot_ms", m.timeBootMs}, {"roll", m.roll},
          {"pitch", m.pitch},             {"yaw", m.yaw},
          {"rollspeed", m.rollspeed},     {"pitchspeed", m.pitchspeed},
          {"yawspeed", m.yawspeed}};
}
json fields(const GlobalPositionInt& m) {
  return {{"time_boot_ms", m.timeBootMs}, {"lat", m.lat}, {"lon", m.lon},
          {"alt", m.alt},                 {"relative_alt", m.relativeAlt},
          {"vx", m.vx},                   {"vy", m.vy},   {"vz", m.vz},
          {"hdg", m.hdg}};
}
json fields(const LocalPositionNed& m) {
  return {{"time_boot_ms", m.timeBootMs},
          {"x", m.x},
          {"y", m.y},
          {"z", m.z},
          {"vx", m.vx},
          {"vy", m.vy},
          {"vz", m.vz}};
}
json fields(const MissionRequest& m) {
  return {{"target_system", m.targetSystem},
          {"target_component", m.targetComponent},
          {"seq", m.seq},
          {"mission_type", m.missionType}};
}
json fields(const MissionCurrent& m) {
  return {{"seq", m.seq},
          {"total", m.total},
          {"mission_state", m.missionState},
          {"mission_mode", m.missionMode},
          {"mission_id", m.missionId},
          {"fence_id", m.fenceId},
          {"rally_points_id", m.rallyPointsId}};
}
json fields(const MissionRequestList& m) {
  return {{"target_system", m.targetSystem},
          {"target_component", m.targetComponent},
          {"mission_type", m.missionType}};
}
json fields(const MissionCount& m) {
  return {{"target_system", m.targetSystem},
          {"target_component", m.targetComponent},
          {"count", m.count},
          {"mission_type", m.missionType},
          {"opaque_id", m.opaqueId}};
}
json fields(const MissionClearAll& m) {
  return {{"target_system", m.targetSystem},
          {"target_component", m.targetComponent},
          {"mission_type", m.missionType}};
}
json fields(const MissionItemReached& m) {
  return {{"seq", m.seq}};
}
json fields(const MissionAck& m) {
  return {{"target_system", m.targetSystem},
          {"target_component", m.targetComponent},
          {"type", m.type},
          {"mission_type", m.missionType},
          {"opaque_id", m.opaqueId}};
}
json fields(const MissionRequestInt& m) {
  return {{"target_system", m.targetSystem},
          {"target_component", m.targetComponent},
          {"seq", m.seq},
          {"mission_type", m.missionType}};
}
json fields(const MissionItemInt& m) {
  return {{"target_system", m.targetSystem},
          {"target_component", m.targetComponent},
          {"seq", m.seq},
          {"frame", m.frame},
          {"command", m.command},
          {"current", m.current},
          {"autocontinue", m.autocontinue},
          {"param1", m.param1},
          {"param2", m.param2},
          {"param3", m.param3},
          {"param4", m.param4},
          {"x", m.x},
          {"y", m.y},
          {"z", m.z},
          {"mission_type", m.missionType}};
}
json fields(const CommandLong& m) {
  return {{"target_system", m.targetSystem},
          {"target_component", m.targetComponent},
          {"command", m.command},
          {"confirmation", m.confirmation},
          {"param1", m.param1},
          {"param2", m.param2},
          {"param3", m.param3},
          {"param4", m.param4},
          {"param5", m.param5},
          {"param6", m.param6},
          {"param7", m.param7}};
}
json fields(const CommandAck& m) {
  return {{"command", m.command},
          {"result", m.result},
          {"progress", m.progress},
          {"result_param2", m.resultParam2},
          {"target_system", m.targetSystem},
          {"target_component", m.targetComponent}};
}
json fields(const StatusText& m) {
  return {{"severity", m.severity}, {"text", m.text}, {"id", m.id}, {"chunk_seq", m.chunkSeq}};
}
json fields(const SetupSigning& m) {
  return {{"target_system", m.targetSystem},
          {"target_component", m.targetComponent},
          {"secret_key", array(m.secretKey)},
          {"initial_timestamp", std::to_string(m.initialTimestamp)}};
}
json fields(const Odometry& m) {
  return {{"time_usec", std::to_string(m.timeUsec)},
          {"frame_id", m.frameId},
          {"child_frame_id", m.childFrameId},
          {"x", m.x},
          {"y", m.y},
          {"z", m.z},
          {"q", array(m.q)},
          {"vx", m.vx},
          {"vy", m.vy},
          {"vz", m.vz},
          {"rollspeed", m.rollspeed},
          {"pitchspeed", m.pitchspeed},
          {"yawspeed", m.yawspeed},
          {"pose_covariance", array(m.poseCovariance)},
          {"velocity_covariance", array(m.velocityCovariance)},
          {"reset_counter", m.resetCounter},
          {"estimator_type", m.estimatorType},
          {"quality", m.quality}};
}

json fieldsOf(const Message& message) {
  return std::visit([](const auto& m) { return fields(m); }, message);
}

// Field by field, so that a failure names the field.
void expectSameFields(const json& ours, const json& theirs, const std::string& message) {
  ASSERT_TRUE(theirs.is_object()) << message;
  EXPECT_EQ(ours.size(), theirs.size()) << message;
  for (const auto& [name, value] : ours.items())
    EXPECT_EQ(value, theirs.value(name, json())) << message << "." << name;
}

// The samples plus messages whose trailing fields are zero, so that truncation is crossed too.
std::vector<Message> interopMessages() {
  std::vector<Message> messages = testing::sampleMessages();
  messages.push_back(MissionCount{1, 1, 3, 0, 0});
  messages.push_back(Odometry{});
  messages.push_back(StatusText{MAV_SEVERITY_INFO, std::string(50, 'z'), 0, 0});
  // The commands the station sends ArduPilot and PX4, as the station builds them.
  for (Autopilot a : {Autopilot::ArduPilot, Autopilot::Px4})
    for (ModeKind mode : {ModeKind::Auto, ModeKind::Hold})
      messages.push_back(*setModeCommand(a, mode));  // 176
  for (Action action : {Action::Start, Action::Stop, Action::EmergencyStop})
    for (const CommandLong& c : planAction(Autopilot::ArduPilot, action).commands)
      messages.push_back(c);  // 224, 176, 400 (arm, disarm, forced)
  messages.push_back(CommandLong{1, 1, MAV_CMD_SET_MESSAGE_INTERVAL, 0, 33, 100000});  // 511
  GlobalPositionInt south;  // negative latitude, west longitude, a heading of 359.99 deg
  south.lat = -353632610;
  south.lon = -1491652300;
  south.hdg = 35999;
  messages.push_back(south);
  return messages;
}

TEST(MavInteropNode, RegistryAgreesOnIdsLengthsAndCrcExtra) {
  const json registry = runNodeJson("registry.mjs", "");
  ASSERT_TRUE(registry.contains("messages"));
  for (const MessageInfo& info : messageInfos()) {
    SCOPED_TRACE(info.name);
    const auto it = std::find_if(registry["messages"].begin(), registry["messages"].end(),
                                 [&](const json& m) { return m["id"] == info.id; });
    ASSERT_NE(it, registry["messages"].end());
    EXPECT_EQ((*it)["name"], info.name);
    EXPECT_EQ((*it)["crcExtra"], info.crcExtra);
    EXPECT_EQ((*it)["minLength"], info.minLength);
    EXPECT_EQ((*it)["maxLength"], info.maxLength);
  }
}

TEST(MavInteropNode, NodeDecodesOurFramesFieldByField) {
  const std::vector<Message> messages = interopMessages();
  FrameEncoder encoder(255, 190);
  Bytes stream;
  for (const Message& m : messages)
    encoder.encode(m, stream);
  const fs::path file = tempPath("bd_ours_to_node.bin");
  writeFile(file, stream);
  const json decoded = runNodeJson("decode.mjs", quoted(file));
  ASSERT_TRUE(decoded.contains("packets"));
  EXPECT_EQ(decoded["invalid"], 0);
  ASSERT_EQ(decoded["packets"].size(), messages.size());
  for (std::size_t i = 0; i < messages.size(); ++i) {
    const json& packet = decoded["packets"][i];
    EXPECT_EQ(packet["msgid"], messageId(messages[i]));
    EXPECT_EQ(packet["seq"], i);
    EXPECT_EQ(packet["sysid"], 255);
    EXPECT_EQ(packet["compid"], 190);
    expectSameFields(fieldsOf(messages[i]), packet["fields"], messageName(messages[i]));
  }
}

TEST(MavInteropNode, WeDecodeNodesFramesFieldByField) {
  const std::vector<Message> messages = interopMessages();
  json input = json::array();
  for (std::size_t i = 0; i < messages.size(); ++i)
    input.push_back({{"msgid", messageId(messages[i])},
                     {"sysid", 1},
                     {"compid", 1},
                     {"seq", (i * 37) % 256},
                     {"fields", fieldsOf(messages[i])}});
  const fs::path in = tempPath("bd_node_input.json"), out = tempPath("bd_node_to_ours.bin");
  std::ofstream(in) << input.dump();
  std::string ignored;
  ASSERT_TRUE(runNode("encode.mjs", quoted(in) + " " + quoted(out), ignored));
  FrameDecoder decoder;
  const std::vector<Frame> frames = decoder.push(readFile(out));
  ASSERT_EQ(frames.size(), messages.size());
  EXPECT_EQ(decoder.stats().badCrc, 0u);
  EXPECT_EQ(decoder.stats().bytesDiscarded, 0u);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(frames[i].seq, (i * 37) % 256);
    const std::optional<Message> m = decodeMessage(frames[i]);
    ASSERT_TRUE(m.has_value()) << "frame " << i;
    EXPECT_TRUE(*m == messages[i]) << messageName(messages[i]);
    expectSameFields(fieldsOf(messages[i]), fieldsOf(*m), messageName(messages[i]));
  }
}

// The CRC_EXTRA of every message node-mavlink knows, for captures that hold messages outside the
// subset (the product's decoder keeps its own subset table).
FrameDecoder::CrcExtraLookup nodeLookup() {
  const json magic = runNodeJson("registry.mjs", "")["magic"];
  std::map<std::uint32_t, std::uint8_t> table;
  for (const auto& [id, crc] : magic.items())
    if (crc.is_number())
      table[static_cast<std::uint32_t>(std::stoul(id))] = crc.get<std::uint8_t>();
  EXPECT_GT(table.size(), 200u);
  return [table](std::uint32_t id) -> std::optional<std::uint8_t> {
    const auto it = table.find(id);
    return it == table.end() ? std::nullopt : std::optional(it->second);
  };
}

void expectSameCountAsNode(const fs::path& capture, const Bytes& bytes, const std::string& args) {
  const json counts = runNodeJson("count.mjs", quoted(capture) + args);
  ASSERT_TRUE(counts.contains("valid"));
  FrameDecoder decoder(nodeLookup());
  const std::vector<Frame> frames = decoder.push(bytes);
  const DecoderStats& s = decoder.stats();
  EXPECT_EQ(counts["invalid"], 0);
  EXPECT_EQ(s.badCrc, 0u);
  EXPECT_EQ(s.frames - s.unknownMessages + s.mavlink1Skipped, counts["valid"].get<std::uint64_t>());
  EXPECT_EQ(s.unknownMessages, counts["unknown"].get<std::uint64_t>());
  EXPECT_EQ(frames.size(), s.frames);
  // The product's decoder (subset table: most ids of a real flight are unknown to it) finds the
  // same frames in the same order, except that unknown ids at the very end may wait for bytes that
  // never come (until then they might hide the start of a real frame).
  FrameDecoder product;
  const std::vector<Frame> productFrames = product.push(bytes);
  ASSERT_LE(productFrames.size(), frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (i >= productFrames.size()) {
      EXPECT_EQ(findMessageInfo(frames[i].msgid), nullptr) << "subset frame " << i << " held";
      continue;
    }
    EXPECT_EQ(productFrames[i].msgid, frames[i].msgid) << "frame " << i;
    EXPECT_EQ(productFrames[i].seq, frames[i].seq) << "frame " << i;
    EXPECT_EQ(productFrames[i].crcChecked, findMessageInfo(frames[i].msgid) != nullptr);
  }
  EXPECT_EQ(product.stats().badCrc, 0u);
  std::cout << capture.filename() << ": " << s.frames << " MAVLink 2 frames (" << s.unknownMessages
            << " unknown ids), " << s.mavlink1Skipped << " MAVLink 1, " << s.bytesDiscarded
            << " bytes discarded, " << s.framesLost << " frames lost, " << s.duplicates
            << " duplicates; node: " << counts << "\n";
}

TEST(MavInteropNode, ReadsTheShippedCaptureWithNodesFrameCountAndNoCrcError) {
  const fs::path capture = kExamples / "mavlink-v2-3412-packets.bin";
  expectSameCountAsNode(capture, readFile(capture), "");
}

TEST(MavInteropNode, ReadsTheGh5CaptureWithNodesFrameCountAndNoCrcError) {
  const fs::path capture = kExamples / "GH-5.bin";
  expectSameCountAsNode(capture, readFile(capture), "");
}

// A tlog is an 8-byte timestamp before each packet; the packets alone go to our decoder.
Bytes packetsOfTlog(const Bytes& tlog) {
  Bytes packets;
  for (std::size_t pos = 8; pos < tlog.size(); pos += 8) {
    const bool v2 = tlog[pos] == kMagicV2;
    EXPECT_TRUE(v2 || tlog[pos] == kMagicV1) << "no packet at byte " << pos;
    if (pos + 3 > tlog.size() || !(v2 || tlog[pos] == kMagicV1))
      break;
    const std::size_t size = v2 ? kHeaderLengthV2 + tlog[pos + 1] + kChecksumLength +
                                      ((tlog[pos + 2] & kIncompatSigned) ? kSignatureLength : 0)
                                : kHeaderLengthV1 + tlog[pos + 1] + kChecksumLength;
    packets.insert(packets.end(), tlog.begin() + pos,
                   tlog.begin() + std::min(pos + size, tlog.size()));
    pos += size;
  }
  return packets;
}

TEST(MavInteropNode, ReadsTheVtolTlogWithNodesFrameCountAndNoCrcError) {
  const fs::path capture = kExamples / "vtol.tlog";
  expectSameCountAsNode(capture, packetsOfTlog(readFile(capture)), " --tlog");
}

// --- signing, both ways -----------------------------------------------------------------------
// node-mavlink checks a signature (MavLinkPacketSignature.matches) but keeps no replay table and
// no clock: replays and old timestamps are checked one way, on node's frames arriving here.

// 2025-01-01 00:00:00 UTC: in node's unit (ms since 1970) and in signing time (10 us since 2015).
constexpr std::int64_t kNodeEpochMs = 1'735'689'600'000;
constexpr SigningTime kSigning2025 = 31'561'920'000'000;
constexpr SigningTime kTicksPerMs = 100;

// Our frames of the interop messages, signed with `key` on link 7 at one tick per frame from 2025.
Bytes ourSignedFrames(const SigningKey& key) {
  SigningClock clock([] { return kSigning2025; });
  FrameEncoder encoder(255, 190);
  encoder.setSigning(key, 7, &clock);
  Bytes stream;
  for (const Message& m : interopMessages())
    encoder.encode(m, stream);
  return stream;
}

json nodeDecodes(const Bytes& stream, const SigningKey& key, const std::string& name) {
  const fs::path file = tempPath(name);
  writeFile(file, stream);
  return runNodeJson("decode.mjs", quoted(file) + " " + key.hex());
}

TEST(MavInteropNode, NodeVerifiesTheSignaturesWeWrite) {
  const std::vector<Message> messages = interopMessages();
  const json decoded = nodeDecodes(ourSignedFrames(testing::testKey(1)), testing::testKey(1),
                                   "bd_signed_to_node.bin");
  ASSERT_TRUE(decoded.contains("packets"));
  EXPECT_EQ(decoded["invalid"], 0);
  ASSERT_EQ(decoded["packets"].size(), messages.size());
  for (std::size_t i = 0; i < messages.size(); ++i) {
    const json& packet = decoded["packets"][i];
    SCOPED_TRACE(messageName(messages[i]));
    ASSERT_TRUE(packet["signature"].is_object());
    EXPECT_EQ(packet["signature"]["matches"], true);
    EXPECT_EQ(packet["signature"]["linkId"], 7);
    EXPECT_EQ(packet["signature"]["timestamp"], kSigning2025 + i);
    expectSameFields(fieldsOf(messages[i]), packet["fields"], messageName(messages[i]));
  }
}

TEST(MavInteropNode, NodeRejectsOurSignaturesWithAWrongKeyOrAFlippedBit) {
  const json wrongKey = nodeDecodes(ourSignedFrames(testing::testKey(1)), testing::testKey(2),
                                    "bd_signed_wrong_key.bin");
  ASSERT_EQ(wrongKey["packets"].size(), interopMessages().size());
  for (const json& packet : wrongKey["packets"])
    EXPECT_EQ(packet["signature"]["matches"], false);

  Bytes stream = ourSignedFrames(testing::testKey(1));
  testing::forgePayload(stream, 2);         // a payload bit, the CRC resealed
  testing::flipSignatureBit(stream, 5, 9);  // a bit of the hash
  testing::flipSignatureBit(stream, 8, 2);  // a bit of the timestamp
  const json edited = nodeDecodes(stream, testing::testKey(1), "bd_signed_flipped.bin");
  EXPECT_EQ(edited["invalid"], 0);  // the CRCs are right: only the signatures tell
  ASSERT_EQ(edited["packets"].size(), interopMessages().size());
  for (std::size_t i = 0; i < edited["packets"].size(); ++i)
    EXPECT_EQ(edited["packets"][i]["signature"]["matches"], !(i == 2 || i == 5 || i == 8)) << i;
}

// The interop messages signed by node-mavlink: with `key` (hex) or a passphrase, from sysid 1
// compid 1 on link 5, at node time 2025-01-01 + `startMs` + i ms. Returns the key node used.
std::string nodeSigns(const json& keyOrPassphrase, std::int64_t startMs, Bytes& stream) {
  const std::vector<Message> messages = interopMessages();
  json input = keyOrPassphrase;
  input["frames"] = json::array();
  for (std::size_t i = 0; i < messages.size(); ++i)
    input["frames"].push_back({{"msgid", messageId(messages[i])},
                               {"sysid", 1},
                               {"compid", 1},
                               {"seq", i},
                               {"linkId", 5},
                               {"timestampMs", kNodeEpochMs + startMs + std::int64_t(i)},
                               {"fields", fieldsOf(messages[i])}});
  const fs::path in = tempPath("bd_sign_input.json"), out = tempPath("bd_node_signed.bin");
  std::ofstream(in) << input.dump();
  std::string output;
  EXPECT_TRUE(runNode("sign.mjs", quoted(in) + " " + quoted(out), output));
  stream = readFile(out);
  return output.empty() ? "" : json::parse(output).value("key", "");
}

struct Receiver {  // our decoder with a key, its clock at 2025-01-01 + `atMs`
  SigningTime wall;
  SigningClock clock{[this] { return wall; }};
  FrameDecoder decoder;
  Receiver(const SigningKey& key, std::int64_t atMs)
      : wall(kSigning2025 + static_cast<SigningTime>(atMs) * kTicksPerMs) {
    decoder.setVerification(key, &clock);
  }
};

TEST(MavInteropNode, WeVerifyTheSignaturesNodeWrites) {
  const std::vector<Message> messages = interopMessages();
  Bytes stream;
  nodeSigns({{"key", testing::testKey(1).hex()}}, 0, stream);
  Receiver ours(testing::testKey(1), 0);
  const std::vector<Frame> frames = ours.decoder.push(stream);
  ASSERT_EQ(frames.size(), messages.size());
  EXPECT_EQ(ours.decoder.stats().signedFrames, messages.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const std::optional<Message> m = decodeMessage(frames[i]);
    ASSERT_TRUE(m.has_value()) << i;
    EXPECT_TRUE(*m == messages[i]) << messageName(messages[i]);
  }
  // Our clock follows node's timestamps: 2025 + (n - 1) ms.
  EXPECT_EQ(ours.clock.now(), kSigning2025 + (messages.size() - 1) * kTicksPerMs);
  FrameDecoder plain;  // no key: not one of them is accepted
  EXPECT_TRUE(plain.push(stream).empty());
  EXPECT_EQ(plain.stats().signedDropped, messages.size());
}

TEST(MavInteropNode, WeRejectNodesFramesWithAWrongKeyOrAFlippedBit) {
  const std::size_t n = interopMessages().size();
  Bytes stream;
  nodeSigns({{"key", testing::testKey(2).hex()}}, 0, stream);
  Receiver wrongKey(testing::testKey(1), 0);
  EXPECT_TRUE(wrongKey.decoder.push(stream).empty());
  EXPECT_EQ(wrongKey.decoder.stats().badSignature, n);

  nodeSigns({{"key", testing::testKey(1).hex()}}, 0, stream);
  testing::forgePayload(stream, 3);
  testing::flipSignatureBit(stream, 6, 11);
  testing::flipSignatureBit(stream, 9, 0);  // the link id
  Receiver ours(testing::testKey(1), 0);
  EXPECT_EQ(ours.decoder.push(stream).size(), n - 3);
  EXPECT_EQ(ours.decoder.stats().badSignature, 3u);
  EXPECT_EQ(ours.decoder.stats().badCrc, 0u);
}

TEST(MavInteropNode, WeRejectNodesFramesReplayedOrTooOld) {
  const std::size_t n = interopMessages().size();
  Bytes stream;
  nodeSigns({{"key", testing::testKey(1).hex()}}, 0, stream);
  Receiver ours(testing::testKey(1), 0);
  EXPECT_EQ(ours.decoder.push(stream).size(), n);
  EXPECT_TRUE(ours.decoder.push(stream).empty());  // the same frames again
  EXPECT_EQ(ours.decoder.stats().replayed, n);
  Bytes older;  // signed by node half a second before the ones already seen: replays too
  nodeSigns({{"key", testing::testKey(1).hex()}}, -500, older);
  EXPECT_TRUE(ours.decoder.push(older).empty());
  EXPECT_EQ(ours.decoder.stats().replayed, 2 * n);

  // A new stream: 61 s behind our clock is refused, 59 s accepted.
  Receiver late(testing::testKey(1), 61'000 + std::int64_t(n));
  EXPECT_TRUE(late.decoder.push(stream).empty());
  EXPECT_EQ(late.decoder.stats().staleTimestamp, n);  // a refused frame opens no stream
  Receiver inTime(testing::testKey(1), 59'000);
  EXPECT_EQ(inTime.decoder.push(stream).size(), n);
}

TEST(MavInteropNode, OurPassphraseKeyIsNodeMavlinks) {
  for (const std::string passphrase :
       {"abc", "correct horse battery staple", "Bulldozer Stra\u00dfe \u2713 \U0001F69C"}) {
    SCOPED_TRACE(passphrase);
    Bytes stream;
    const std::string nodeKey = nodeSigns({{"passphrase", passphrase}}, 0, stream);
    EXPECT_EQ(keyFromPassphrase(passphrase).hex(), nodeKey);
    Receiver ours(keyFromPassphrase(passphrase), 0);
    EXPECT_EQ(ours.decoder.push(stream).size(), interopMessages().size());
  }
}

TEST(MavInteropNode, WithAKeyOnlyNodesUnsignedRadioStatusIsAccepted) {
  const json radio = {{"rssi", 200},    {"remrssi", 180}, {"txbuf", 90}, {"noise", 40},
                      {"remnoise", 30}, {"rxerrors", 1},  {"fixed", 2}};
  const json input = json::array(
      {{{"msgid", kRadioStatusId}, {"sysid", 51}, {"compid", 68}, {"seq", 0}, {"fields", radio}},
       {{"msgid", 0}, {"sysid", 1}, {"compid", 1}, {"seq", 1}, {"fields", fieldsOf(Heartbeat{})}}});
  const fs::path in = tempPath("bd_unsigned_input.json"), out = tempPath("bd_node_unsigned.bin");
  std::ofstream(in) << input.dump();
  std::string ignored;
  ASSERT_TRUE(runNode("encode.mjs", quoted(in) + " " + quoted(out), ignored));
  Receiver ours(testing::testKey(1), 0);
  const std::vector<Frame> frames = ours.decoder.push(readFile(out));
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].msgid, kRadioStatusId);
  EXPECT_EQ(ours.decoder.stats().unsignedDropped, 1u);  // the heartbeat
}

}  // namespace
}  // namespace bd::mav
