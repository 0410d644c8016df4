// SPDX-License-Identifier: MIT
// Fuzz target: the scenario file (loadScenario, which loads the map it names with loadMap). The
// input is "<scenario yaml>\n--8<--\n<map yaml>\n--8<--\n<image bytes>", written as scenario.yaml,
// map.yaml and map.pgm in a scratch directory (the seeds name them; the fuzzer may name any file).
// InputError is the expected failure; a loaded grid is never empty.
#include <cstdint>

#include "fuzz_support.h"
#include "planner/map/scenario_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto parts = bd::fuzz::splitParts(data, size, 3);
  const auto scenario = bd::fuzz::writeScratch("scenario.yaml", parts[0]);
  bd::fuzz::writeScratch("map.yaml", parts[1]);
  bd::fuzz::writeScratch("map.pgm", parts[2]);
  bd::fuzz::expectInputErrorOnly([&] {
    const auto map = bd::loadScenario(scenario);
    BD_FUZZ_CHECK(map.grid.width() > 0 && map.grid.height() > 0);
  });
  return 0;
}
