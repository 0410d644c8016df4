// SPDX-License-Identifier: MIT
// Fuzz target: the Moving AI .scen reader (loadMovingAiScenarios; the input is written to a scratch
// file). InputError is the expected failure; every query read has its cells' centres as start and
// goal.
#include <cstdint>
#include <string_view>

#include "fuzz_support.h"
#include "planner/map/movingai_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = bd::fuzz::writeScratch(
      "fuzz.scen", std::string_view(reinterpret_cast<const char*>(data), size));
  bd::fuzz::expectInputErrorOnly([&] {
    for (const auto& q : bd::loadMovingAiScenarios(path)) {
      BD_FUZZ_CHECK(q.start == bd::centreOf(q.startCell));
      BD_FUZZ_CHECK(q.goal == bd::centreOf(q.goalCell));
    }
  });
  return 0;
}
