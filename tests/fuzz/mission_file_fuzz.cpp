// SPDX-License-Identifier: MIT
// Fuzz target: the mission file reader (parseMissionFile, planner/link/plan_files.h). The first
// byte picks the file's name (.plan, .waypoints, or .txt, read by its content), the rest is its
// text. InputError is the expected failure; a file read has at least one waypoint, every latitude
// and longitude in range, every map point finite, and its path written again reads back as as
// many waypoints.
#include <cmath>
#include <cstdint>
#include <string>

#include "fuzz_support.h"
#include "planner/link/plan_files.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0)
    return 0;
  static const char* const kNames[] = {"fuzz.plan", "fuzz.waypoints", "fuzz.txt"};
  const std::string name = kNames[data[0] % 3];
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  const bd::GeoDatum datum{47.397742, 8.545594, 0.0};
  bd::fuzz::expectInputErrorOnly([&] {
    const bd::mav::MissionFile read = bd::mav::parseMissionFile(text, name, datum);
    BD_FUZZ_CHECK(!read.waypoints.empty());
    BD_FUZZ_CHECK(read.worldPath.size() == read.waypoints.size());
    for (std::size_t i = 0; i < read.waypoints.size(); ++i) {
      const bd::GeoPoint& g = read.waypoints[i];
      BD_FUZZ_CHECK(std::fabs(g.latitude) <= 90.0 && std::fabs(g.longitude) <= 180.0);
      BD_FUZZ_CHECK(std::isfinite(read.worldPath[i].x) && std::isfinite(read.worldPath[i].y));
    }
    const bd::mav::MissionFile again = bd::mav::parseMissionFile(
        bd::mav::formatWaypointFile(read.worldPath, datum), "again.waypoints", datum);
    BD_FUZZ_CHECK(again.waypoints.size() == read.waypoints.size());
  });
  return 0;
}
