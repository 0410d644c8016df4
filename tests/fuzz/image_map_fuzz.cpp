// SPDX-License-Identifier: MIT
// Fuzz target: a plain image as a map (loadImageMap, OpenCV's decoders behind it). The input's
// first byte picks the file's extension, the rest are the image bytes, written to a scratch file.
// InputError is the expected failure; a loaded grid is never empty.
#include <array>
#include <cstdint>
#include <string_view>

#include "fuzz_support.h"
#include "planner/map/image_map_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0)
    return 0;
  static constexpr std::array<const char*, 6> kExtensions = {".png", ".pgm", ".ppm",
                                                             ".bmp", ".jpg", ".tiff"};
  const auto path = bd::fuzz::writeScratch(
      std::string("image") + kExtensions[data[0] % kExtensions.size()],
      std::string_view(reinterpret_cast<const char*>(data + 1), size - 1));
  bd::fuzz::expectInputErrorOnly([&] {
    const auto map = bd::loadImageMap(path);
    BD_FUZZ_CHECK(map.grid.width() > 0 && map.grid.height() > 0);
  });
  return 0;
}
