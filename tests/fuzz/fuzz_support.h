// SPDX-License-Identifier: MIT
// Helpers shared by the fuzz targets: a check that aborts (libFuzzer reports it as a crash), the
// expected-failure wrapper around the file parsers, fuzz-chosen MAVLink messages passed through the
// real encoder and decoder, and a per-process scratch directory for the parsers that read files.
#pragma once

#include <fuzzer/FuzzedDataProvider.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <unistd.h>
#include <vector>

#include "planner/core/input_error.h"
#include "planner/link/frame_codec.h"
#include "planner/link/messages.h"

namespace bd::fuzz {

// An invariant the fuzzed code broke: print it and abort (a libFuzzer "deadly signal" finding).
#define BD_FUZZ_CHECK(condition)                                                      \
  do {                                                                                \
    if (!(condition)) {                                                               \
      std::fprintf(stderr, "fuzz invariant failed: %s (%s:%d)\n", #condition, __FILE__, \
                   __LINE__);                                                         \
      std::abort();                                                                   \
    }                                                                                 \
  } while (false)

// Runs a parser: InputError is the documented failure; any other exception escapes to libFuzzer
// (an uncaught exception aborts: a finding).
template <typename F>
void expectInputErrorOnly(F&& parse) {
  try {
    parse();
  } catch (const bd::InputError&) {
  }
}

// A scratch directory of this process (libFuzzer may run jobs in parallel), removed at exit.
inline const std::filesystem::path& scratchDir() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() /
             ("bd_fuzz_" + std::to_string(static_cast<long>(::getpid())));
    std::filesystem::create_directories(d);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(scratchDir(), ec);
    });
    return d;
  }();
  return dir;
}

inline std::string writeScratch(const std::string& name, std::string_view bytes) {
  const auto path = scratchDir() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path.string();
}

// Splits the input at each "\n--8<--\n" (the seeds use it between the files of one case).
inline std::vector<std::string_view> splitParts(const std::uint8_t* data, std::size_t size,
                                                std::size_t maxParts) {
  static constexpr std::string_view kSeparator = "\n--8<--\n";
  std::string_view rest(reinterpret_cast<const char*>(data), size);
  std::vector<std::string_view> parts;
  while (parts.size() + 1 < maxParts) {
    const auto at = rest.find(kSeparator);
    if (at == std::string_view::npos)
      break;
    parts.push_back(rest.substr(0, at));
    rest.remove_prefix(at + kSeparator.size());
  }
  parts.push_back(rest);
  parts.resize(maxParts);
  return parts;
}

// A message of the link's subset chosen by the fuzzer: an id, then a payload of fuzz bytes,
// unpacked by the codec and sent through a real FrameEncoder -> FrameDecoder -> decodeMessage (the
// path every received byte takes). With `addressTo`, the target fields are set to it (else the
// state machines would ignore nearly every message).
struct FuzzMessage {
  mav::Message message;
  std::uint8_t fromSystem = 0, fromComponent = 0;
};

inline std::optional<FuzzMessage> consumeMessage(FuzzedDataProvider& in, std::uint8_t targetSystem,
                                                 std::uint8_t targetComponent,
                                                 std::uint8_t peerSystem,
                                                 std::uint8_t peerComponent) {
  const auto infos = mav::messageInfos();
  const auto& info = infos[in.ConsumeIntegralInRange<std::size_t>(0, infos.size() - 1)];
  const auto length = in.ConsumeIntegralInRange<std::size_t>(0, info.maxLength);
  const auto payload = in.ConsumeBytes<std::uint8_t>(length);
  auto message = mav::unpackPayload(info.id, payload);
  BD_FUZZ_CHECK(message.has_value());  // any payload up to maxLength unpacks
  const std::uint8_t flags = in.ConsumeIntegral<std::uint8_t>();
  if ((flags & 1) == 0) {
    std::visit(
        [&](auto& m) {
          if constexpr (requires { m.targetSystem; m.targetComponent; }) {
            m.targetSystem = targetSystem;
            m.targetComponent = targetComponent;
          }
        },
        *message);
  }
  if ((flags & 8) == 0) {
    // Well formed for the mission protocol: the mission type, a small sequence number, an item
    // the receiver accepts (else nearly every item would be refused at its first field).
    std::visit(
        [&](auto& m) {
          if constexpr (requires { m.missionType; })
            m.missionType = mav::MAV_MISSION_TYPE_MISSION;
          if constexpr (requires { m.seq; })
            m.seq = static_cast<std::uint16_t>(m.seq % 8);
          if constexpr (std::is_same_v<std::decay_t<decltype(m)>, mav::MissionItemInt>) {
            m.frame = mav::MAV_FRAME_LOCAL_NED;
            m.command = mav::MAV_CMD_NAV_WAYPOINT;
          }
        },
        *message);
  }
  FuzzMessage out;
  out.fromSystem = (flags & 2) == 0 ? peerSystem : in.ConsumeIntegral<std::uint8_t>();
  out.fromComponent = (flags & 4) == 0 ? peerComponent : in.ConsumeIntegral<std::uint8_t>();

  // Through the codec: whatever unpacks must encode into one frame that decodes again.
  mav::FrameEncoder encoder(out.fromSystem, out.fromComponent);
  mav::FrameDecoder decoder;
  const auto frames = decoder.push(encoder.encode(*message));
  BD_FUZZ_CHECK(frames.size() == 1);
  auto decoded = mav::decodeMessage(frames.front());
  BD_FUZZ_CHECK(decoded.has_value());
  BD_FUZZ_CHECK(decoded->index() == message->index());
  out.message = std::move(*decoded);
  return out;
}

}  // namespace bd::fuzz
