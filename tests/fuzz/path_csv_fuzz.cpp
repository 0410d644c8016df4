// SPDX-License-Identifier: MIT
// Fuzz target: the path CSV parser (parsePathCsv). InputError is the expected failure; a parsed
// path has at least one waypoint, every coordinate finite, and formatting it parses back to the
// same path.
#include <cmath>
#include <cstdint>
#include <string>

#include "fuzz_support.h"
#include "planner/tracking/path_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  bd::fuzz::expectInputErrorOnly([&] {
    const bd::Path path = bd::parsePathCsv(text, "fuzz.csv");
    BD_FUZZ_CHECK(!path.empty());
    for (const auto& p : path)
      BD_FUZZ_CHECK(std::isfinite(p.x) && std::isfinite(p.y));
    const bd::Path again = bd::parsePathCsv(bd::formatPathCsv(path), "again.csv");
    BD_FUZZ_CHECK(again == path);
  });
  return 0;
}
