// SPDX-License-Identifier: MIT
// Fuzz target: the workstation side of a mission upload (MissionUploader) fed fuzz-chosen
// messages (through the real encoder and decoder, fuzz_support.h), ticks, restarts, cancels and
// link losses, with a fake clock advancing by fuzz-chosen steps. Invariants:
//   - Accepted only after the last item went out (or for an empty mission), then acknowledged ==
//     total;
//   - every item sent is one of the mission's, with its own seq; acknowledged in [0, total];
//   - a finished upload (Accepted / Failed) stays finished until start(); Failed names an error.
#include <cstdint>
#include <vector>

#include "fuzz_support.h"
#include "planner/link/mission_uploader.h"

using namespace bd::mav;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  UploadOptions options;
  options.maxRetries = in.ConsumeIntegralInRange<int>(0, 5);
  MissionUploader uploader(options);
  Millis now = in.ConsumeIntegral<std::int32_t>();

  std::vector<MissionItemInt> items;
  bool lastItemSent = false;
  auto start = [&] {
    items.assign(in.ConsumeIntegralInRange<std::size_t>(0, 12), MissionItemInt{});
    for (std::size_t i = 0; i < items.size(); ++i)
      items[i].x = static_cast<std::int32_t>(i * 1000);
    uploader.start(items, now);
    lastItemSent = false;
  };
  start();

  while (in.remaining_bytes() > 0) {
    now += in.ConsumeIntegralInRange<Millis>(0, 2000);
    const auto before = uploader.status();
    bool restarted = false;
    switch (in.ConsumeIntegralInRange<int>(0, 9)) {
      case 0:
        uploader.tick(now);
        break;
      case 1:
        start();
        restarted = true;
        break;
      case 2:
        if (in.ConsumeBool())
          uploader.cancel(now);
        else
          uploader.linkLost(now);
        break;
      default: {
        const auto m = bd::fuzz::consumeMessage(in, options.ownSystem, options.ownComponent,
                                                options.targetSystem, options.targetComponent);
        if (m)
          uploader.handle(m->message, m->fromSystem, m->fromComponent, now);
        break;
      }
    }
    for (const auto& sent : uploader.takeOutbox()) {
      if (const auto* item = std::get_if<MissionItemInt>(&sent)) {
        BD_FUZZ_CHECK(item->seq < items.size());
        BD_FUZZ_CHECK(item->x == items[item->seq].x);
        if (item->seq + 1u == items.size())
          lastItemSent = true;
      }
    }
    const auto& status = uploader.status();
    BD_FUZZ_CHECK(status.total == static_cast<int>(items.size()));
    BD_FUZZ_CHECK(status.acknowledged >= 0 && status.acknowledged <= status.total);
    if (status.state == UploadState::Accepted) {
      BD_FUZZ_CHECK(lastItemSent || items.empty());
      BD_FUZZ_CHECK(status.acknowledged == status.total);
    }
    if (status.state == UploadState::Failed)
      BD_FUZZ_CHECK(status.error != UploadError::None);
    if (!restarted && before.state != UploadState::InProgress)
      BD_FUZZ_CHECK(status.state == before.state && status.error == before.error);
  }
  return 0;
}
