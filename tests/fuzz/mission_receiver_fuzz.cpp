// SPDX-License-Identifier: MIT
// Fuzz target: the vehicle side of the mission protocol (MissionReceiver) fed fuzz-chosen messages
// (through the real encoder and decoder, fuzz_support.h) from fuzz-chosen senders, with a fake
// clock that advances by fuzz-chosen steps between messages and ticks. Invariants:
//   - mission() changes only together with acceptedCount(), and then either to the empty mission
//     (MISSION_CLEAR_ALL or MISSION_COUNT 0) or to a complete mission whose size is the count of
//     the last MISSION_COUNT that started a reception, items numbered 0..n-1, LOCAL_NED waypoints;
//   - while receiving, the expected item lies in [0, count).
#include <cstdint>
#include <vector>

#include "fuzz_support.h"
#include "planner/link/mission_receiver.h"

using namespace bd::mav;

namespace {

bool asksForFirstItem(const std::vector<Message>& sent) {
  for (const auto& m : sent) {
    if (const auto* r = std::get_if<MissionRequestInt>(&m); r && r->seq == 0)
      return true;
    if (const auto* r = std::get_if<MissionRequest>(&m); r && r->seq == 0)
      return true;
  }
  return false;
}

// Compared as wire bytes: a NaN parameter is not == itself.
bool sameMission(const std::vector<MissionItemInt>& a, const std::vector<MissionItemInt>& b) {
  if (a.size() != b.size())
    return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (packPayload(a[i]) != packPayload(b[i]))
      return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  ReceiverOptions options;
  options.capacity = in.ConsumeIntegralInRange<int>(0, 40);  // small: NO_SPACE is reachable
  options.maxRetries = in.ConsumeIntegralInRange<int>(0, 5);
  MissionReceiver receiver(1, 1, options);
  Millis now = in.ConsumeIntegral<std::int32_t>();

  std::vector<MissionItemInt> mission = receiver.mission();
  std::uint64_t accepted = receiver.acceptedCount();
  int lastCount = -1;  // count of the last MISSION_COUNT that started a reception
  while (in.remaining_bytes() > 0) {
    now += in.ConsumeIntegralInRange<Millis>(0, 400);
    bool clear = false;
    const auto op = in.ConsumeIntegralInRange<int>(0, 3);
    if (op == 0) {
      receiver.tick(now);
    } else {
      const auto m = bd::fuzz::consumeMessage(in, 1, 1, 255, 190);
      if (!m)
        break;
      (void)receiver.takeOutbox();
      const auto before = receiver.acceptedCount();
      receiver.handle(m->message, m->fromSystem, m->fromComponent, now);
      const auto sent = receiver.takeOutbox();
      if (const auto* c = std::get_if<MissionCount>(&m->message)) {
        // A COUNT that (re)starts a reception asks for item 0 at once; COUNT 0 accepts at once.
        if (asksForFirstItem(sent) || receiver.acceptedCount() != before)
          lastCount = c->count;
      }
      clear = std::holds_alternative<MissionClearAll>(m->message);
    }
    (void)receiver.takeOutbox();

    if (receiver.receiving()) {
      BD_FUZZ_CHECK(lastCount > 0);
      BD_FUZZ_CHECK(receiver.expectedItem() >= 0 && receiver.expectedItem() < lastCount);
    }
    if (receiver.acceptedCount() != accepted) {
      BD_FUZZ_CHECK(receiver.acceptedCount() == accepted + 1);
      const auto& now_mission = receiver.mission();
      if (clear) {
        BD_FUZZ_CHECK(now_mission.empty());
      } else {
        BD_FUZZ_CHECK(static_cast<int>(now_mission.size()) == lastCount);
        for (std::size_t i = 0; i < now_mission.size(); ++i) {
          BD_FUZZ_CHECK(now_mission[i].seq == i);
          BD_FUZZ_CHECK(now_mission[i].frame == MAV_FRAME_LOCAL_NED);
          BD_FUZZ_CHECK(now_mission[i].command == MAV_CMD_NAV_WAYPOINT);
        }
      }
      accepted = receiver.acceptedCount();
      mission = now_mission;
    } else {
      BD_FUZZ_CHECK(sameMission(receiver.mission(), mission));
    }
  }
  return 0;
}
