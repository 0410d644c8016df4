// SPDX-License-Identifier: MIT
// Fuzz target: the ROS map_server reader (loadRosMap: the YAML and the image it names). The input
// is "<yaml>\n--8<--\n<image bytes>": the YAML goes to map.yaml and the image bytes to map.pgm in a
// scratch directory (the seeds name `image: map.pgm`; the fuzzer may name anything). InputError is
// the expected failure; a loaded grid is never empty.
#include <cstdint>

#include "fuzz_support.h"
#include "planner/map/ros_map_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto parts = bd::fuzz::splitParts(data, size, 2);
  const auto yaml = bd::fuzz::writeScratch("map.yaml", parts[0]);
  bd::fuzz::writeScratch("map.pgm", parts[1]);
  bd::fuzz::expectInputErrorOnly([&] {
    const auto map = bd::loadRosMap(yaml);
    BD_FUZZ_CHECK(map.grid.width() > 0 && map.grid.height() > 0);
  });
  return 0;
}
