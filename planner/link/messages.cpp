// SPDX-License-Identifier: MIT
// The subset's MessageInfo table and the payload packing of every message in wire order.
#include "planner/link/messages.h"

#include <algorithm>
#include <array>
#include <bit>
#include <concepts>
#include <cstring>
#include <type_traits>
#include <utility>

namespace bd::mav {
namespace {

// In variant order (which is id order), so that the variant's index is the table's index.
// CRC_EXTRA as the MAVLink generator computes it (see tests/planner/link/messages_test.cpp, which
// recomputes every value from the XML field lists); lengths: base fields / with extensions.
constexpr std::array<MessageInfo, std::variant_size_v<Message>> kInfos{{
    {0, "HEARTBEAT", 50, 9, 9},
    {30, "ATTITUDE", 39, 28, 28},
    {32, "LOCAL_POSITION_NED", 185, 28, 28},
    {33, "GLOBAL_POSITION_INT", 104, 28, 28},
    {40, "MISSION_REQUEST", 230, 4, 5},
    {42, "MISSION_CURRENT", 28, 2, 18},
    {43, "MISSION_REQUEST_LIST", 132, 2, 3},
    {44, "MISSION_COUNT", 221, 4, 9},
    {45, "MISSION_CLEAR_ALL", 232, 2, 3},
    {46, "MISSION_ITEM_REACHED", 11, 2, 2},
    {47, "MISSION_ACK", 153, 3, 8},
    {51, "MISSION_REQUEST_INT", 196, 4, 5},
    {73, "MISSION_ITEM_INT", 38, 37, 38},
    {76, "COMMAND_LONG", 152, 33, 33},
    {77, "COMMAND_ACK", 143, 3, 10},
    {253, "STATUSTEXT", 83, 51, 54},
    {256, "SETUP_SIGNING", 71, 42, 42},
    {331, "ODOMETRY", 91, 230, 233},
}};

constexpr std::size_t kStatusTextLength = 50;

// A char[N] field held in a std::string (S is std::string or const std::string).
template <class S>
struct CharArray {
  S& text;
  std::size_t length;
};

// Appends fields little endian, in the order they are given.
class PayloadWriter {
 public:
  explicit PayloadWriter(std::vector<std::uint8_t>& out) : m_out(out) {}

  template <class... T>
  void operator()(const T&... fields) {
    (put(fields), ...);
  }

 private:
  template <class T>
  requires std::is_arithmetic_v<T>
  void put(T value) {
    std::array<std::uint8_t, sizeof(T)> bytes;
    std::memcpy(bytes.data(), &value, sizeof(T));
    if constexpr (std::endian::native == std::endian::big)
      std::reverse(bytes.begin(), bytes.end());
    m_out.insert(m_out.end(), bytes.begin(), bytes.end());
  }
  template <class T, std::size_t N>
  void put(const std::array<T, N>& values) {
    for (const T& v : values)
      put(v);
  }
  template <class S>
  void put(const CharArray<S>& chars) {
    for (std::size_t i = 0; i < chars.length; ++i)
      m_out.push_back(i < chars.text.size() ? static_cast<std::uint8_t>(chars.text[i]) : 0);
  }

  std::vector<std::uint8_t>& m_out;
};

// Reads fields little endian from a payload already zero-extended to the message's full length.
class PayloadReader {
 public:
  explicit PayloadReader(std::span<const std::uint8_t> bytes) : m_bytes(bytes) {}

  template <class... T>
  void operator()(T&... fields) {
    (get(fields), ...);
  }

 private:
  template <class T>
  requires std::is_arithmetic_v<T>
  void get(T& value) {
    std::array<std::uint8_t, sizeof(T)> bytes;
    std::copy_n(m_bytes.begin() + m_pos, sizeof(T), bytes.begin());
    if constexpr (std::endian::native == std::endian::big)
      std::reverse(bytes.begin(), bytes.end());
    std::memcpy(&value, bytes.data(), sizeof(T));
    m_pos += sizeof(T);
  }
  template <class T, std::size_t N>
  void get(std::array<T, N>& values) {
    for (T& v : values)
      get(v);
  }
  template <class S>
  void get(CharArray<S>& chars) {
    const auto* first = reinterpret_cast<const char*>(m_bytes.data() + m_pos);
    chars.text.assign(first, strnlen(first, chars.length));  // NUL-terminated unless full
    m_pos += chars.length;
  }

  std::span<const std::uint8_t> m_bytes;
  std::size_t m_pos = 0;
};

template <class M, class T>
concept Is = std::same_as<std::remove_const_t<M>, T>;

// Each message's fields in wire order: base fields by type size, largest first (stable in the
// XML's order), then the extensions in the XML's order. M is the message, const or not.
template <class Io, Is<Heartbeat> M>
void wire(Io& io, M& m) {
  io(m.customMode, m.type, m.autopilot, m.baseMode, m.systemStatus, m.mavlinkVersion);
}
template <class Io, Is<LocalPositionNed> M>
void wire(Io& io, M& m) {
  io(m.timeBootMs, m.x, m.y, m.z, m.vx, m.vy, m.vz);
}
template <class Io, Is<Attitude> M>
void wire(Io& io, M& m) {
  io(m.timeBootMs, m.roll, m.pitch, m.yaw, m.rollspeed, m.pitchspeed, m.yawspeed);
}
template <class Io, Is<GlobalPositionInt> M>
void wire(Io& io, M& m) {
  io(m.timeBootMs, m.lat, m.lon, m.alt, m.relativeAlt, m.vx, m.vy, m.vz, m.hdg);
}
template <class Io, Is<MissionRequest> M>
void wire(Io& io, M& m) {
  io(m.seq, m.targetSystem, m.targetComponent, m.missionType);
}
template <class Io, Is<MissionCurrent> M>
void wire(Io& io, M& m) {
  io(m.seq, m.total, m.missionState, m.missionMode, m.missionId, m.fenceId, m.rallyPointsId);
}
template <class Io, Is<MissionRequestList> M>
void wire(Io& io, M& m) {
  io(m.targetSystem, m.targetComponent, m.missionType);
}
template <class Io, Is<MissionCount> M>
void wire(Io& io, M& m) {
  io(m.count, m.targetSystem, m.targetComponent, m.missionType, m.opaqueId);
}
template <class Io, Is<MissionClearAll> M>
void wire(Io& io, M& m) {
  io(m.targetSystem, m.targetComponent, m.missionType);
}
template <class Io, Is<MissionItemReached> M>
void wire(Io& io, M& m) {
  io(m.seq);
}
template <class Io, Is<MissionAck> M>
void wire(Io& io, M& m) {
  io(m.targetSystem, m.targetComponent, m.type, m.missionType, m.opaqueId);
}
template <class Io, Is<MissionRequestInt> M>
void wire(Io& io, M& m) {
  io(m.seq, m.targetSystem, m.targetComponent, m.missionType);
}
template <class Io, Is<MissionItemInt> M>
void wire(Io& io, M& m) {
  io(m.param1, m.param2, m.param3, m.param4, m.x, m.y, m.z, m.seq, m.command);
  io(m.targetSystem, m.targetComponent, m.frame, m.current, m.autocontinue, m.missionType);
}
template <class Io, Is<CommandLong> M>
void wire(Io& io, M& m) {
  io(m.param1, m.param2, m.param3, m.param4, m.param5, m.param6, m.param7);
  io(m.command, m.targetSystem, m.targetComponent, m.confirmation);
}
template <class Io, Is<CommandAck> M>
void wire(Io& io, M& m) {
  io(m.command, m.result, m.progress, m.resultParam2, m.targetSystem, m.targetComponent);
}
template <class Io, Is<StatusText> M>
void wire(Io& io, M& m) {
  CharArray<std::remove_reference_t<decltype((m.text))>> text{m.text, kStatusTextLength};
  io(m.severity, text, m.id, m.chunkSeq);
}
template <class Io, Is<SetupSigning> M>
void wire(Io& io, M& m) {
  io(m.initialTimestamp, m.targetSystem, m.targetComponent, m.secretKey);
}
template <class Io, Is<Odometry> M>
void wire(Io& io, M& m) {
  io(m.timeUsec, m.x, m.y, m.z, m.q, m.vx, m.vy, m.vz, m.rollspeed, m.pitchspeed, m.yawspeed);
  io(m.poseCovariance, m.velocityCovariance, m.frameId, m.childFrameId);
  io(m.resetCounter, m.estimatorType, m.quality);
}

template <class T>
Message unpackAs(std::span<const std::uint8_t> fullPayload) {
  T message{};
  PayloadReader reader(fullPayload);
  wire(reader, message);
  return message;
}

using Unpacker = Message (*)(std::span<const std::uint8_t>);

template <std::size_t... I>
constexpr std::array<Unpacker, sizeof...(I)> makeUnpackers(std::index_sequence<I...>) {
  return {&unpackAs<std::variant_alternative_t<I, Message>>...};
}
constexpr auto kUnpackers = makeUnpackers(std::make_index_sequence<std::variant_size_v<Message>>{});

}  // namespace

std::span<const MessageInfo> messageInfos() {
  return kInfos;
}

const MessageInfo* findMessageInfo(std::uint32_t id) {
  const auto it = std::find_if(kInfos.begin(), kInfos.end(),
                               [id](const MessageInfo& info) { return info.id == id; });
  return it == kInfos.end() ? nullptr : &*it;
}

std::uint32_t messageId(const Message& message) {
  return kInfos[message.index()].id;
}

const char* messageName(const Message& message) {
  return kInfos[message.index()].name;
}

std::vector<std::uint8_t> packPayload(const Message& message) {
  std::vector<std::uint8_t> out;
  out.reserve(kInfos[message.index()].maxLength);
  PayloadWriter writer(out);
  std::visit([&writer](const auto& m) { wire(writer, m); }, message);
  return out;
}

std::optional<Message> unpackPayload(std::uint32_t id, std::span<const std::uint8_t> payload) {
  const MessageInfo* info = findMessageInfo(id);
  if (info == nullptr || payload.size() > info->maxLength)
    return std::nullopt;
  std::vector<std::uint8_t> full(info->maxLength, 0);  // truncated zeros come back
  std::copy(payload.begin(), payload.end(), full.begin());
  return kUnpackers[static_cast<std::size_t>(info - kInfos.data())](full);
}

}  // namespace bd::mav
