// SPDX-License-Identifier: MIT
// Fuzz target: the Moving AI .map reader (loadMovingAiMap; it reads a file, so the input is written
// to a scratch file first). InputError is the expected failure; a loaded grid is never empty.
#include <cstdint>
#include <string_view>

#include "fuzz_support.h"
#include "planner/map/movingai_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = bd::fuzz::writeScratch(
      "fuzz.map", std::string_view(reinterpret_cast<const char*>(data), size));
  bd::fuzz::expectInputErrorOnly([&] {
    const auto map = bd::loadMovingAiMap(path);
    BD_FUZZ_CHECK(map.grid.width() > 0 && map.grid.height() > 0);
  });
  return 0;
}
