// SPDX-License-Identifier: MIT
// Fuzz target: the MAVLink 2 frame decoder. The input's front is the byte stream, its back the
// chunk sizes it is pushed in (FuzzedDataProvider takes integers from the end); every frame found
// goes through decodeMessage. Invariants: the frames do not depend on how the stream was chunked
// (the same bytes pushed at once give the same frames), the stats count what push returned, and a
// CRC-checked frame of a known id decodes.
#include <cstdint>
#include <tuple>
#include <vector>

#include "fuzz_support.h"
#include "planner/link/frame_codec.h"

namespace {

using Key = std::tuple<std::uint32_t, std::uint8_t, std::uint8_t, std::uint8_t, bool,
                       std::vector<std::uint8_t>>;

Key keyOf(const bd::mav::Frame& f) {
  return {f.msgid, f.seq, f.sysid, f.compid, f.crcChecked, f.payload};
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  bd::mav::FrameDecoder chunked;
  std::vector<std::uint8_t> stream;
  std::vector<Key> chunkedFrames;
  while (in.remaining_bytes() > 0) {
    const auto chunk = in.ConsumeIntegralInRange<std::size_t>(0, 300);
    const auto bytes = in.ConsumeBytes<std::uint8_t>(chunk);
    stream.insert(stream.end(), bytes.begin(), bytes.end());
    for (const auto& frame : chunked.push(bytes)) {
      chunkedFrames.push_back(keyOf(frame));
      const auto message = bd::mav::decodeMessage(frame);
      if (frame.crcChecked)
        BD_FUZZ_CHECK(message.has_value());
      else
        BD_FUZZ_CHECK(!message.has_value());
    }
  }
  BD_FUZZ_CHECK(chunked.stats().frames == chunkedFrames.size());

  bd::mav::FrameDecoder whole;
  std::vector<Key> wholeFrames;
  for (const auto& frame : whole.push(stream))
    wholeFrames.push_back(keyOf(frame));
  BD_FUZZ_CHECK(wholeFrames == chunkedFrames);
  return 0;
}
