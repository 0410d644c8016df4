// SPDX-License-Identifier: MIT
// Dev program, not a test: plans the property test's random maps (7 families x N seeds, every
// fourth with a robot radius, as bulldozer_property_test.cpp) with the default and the flood fill
// and prints one line per plan: the scenario, the status and every path point with 17 digits. Built
// on two versions of the planner, `diff` of the outputs says whether the paths are identical
// (scripts/compare-paths.sh).
//   bulldozer_path_dump [N=75] [MAP.yaml ...]   (the maps with their own start and goal, defaults,
//                                               paper and flood fill, point robot and 0.05 m)
// BULLDOZER_DUMP_SET="name=value,..." adds planner parameters to every plan (e.g. stages=paper, to
// compare the paper's construction against a build from before issue #25);
// BULLDOZER_DUMP_DIAGNOSTICS=1 adds the random maps' diagnostics (name=value) after the points.
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>

#include "planner/bulldozer/bulldozer_planner.h"
#include "planner/map/map_io.h"
#include "tests/support/random_maps.h"

namespace {

// The parameters BULLDOZER_DUMP_SET names, on top of `p`.
void addDumpParameters(bd::ParameterSet& p) {
  const char* env = std::getenv("BULLDOZER_DUMP_SET");
  if (!env)
    return;
  std::stringstream list(env);
  std::string item;
  while (std::getline(list, item, ','))
    if (const auto eq = item.find('='); eq != std::string::npos)
      p.set(item.substr(0, eq), item.substr(eq + 1));
}

}  // namespace

int main(int argc, char** argv) {
  const int perFamily = argc > 1 ? std::atoi(argv[1]) : 75;
  for (const char* fill : {"paper", "flood"}) {
    bd::BulldozerPlanner planner;
    for (int f = 0; f < bd::test::kMapFamilyCount; ++f)
      for (int i = 0; i < perFamily; ++i) {
        bd::test::Scenario s = bd::test::makeScenario(static_cast<bd::test::MapFamily>(f),
                                                      static_cast<std::uint64_t>(i));
        s.map.setResolution(0.05);
        auto map = std::make_shared<const bd::OccupancyGrid>(s.map);
        bd::ParameterSet p;
        p.set("fill", fill);
        p.set("robot-radius", std::to_string(i % 4 == 3 ? 1.5 * 0.05 : 0.0));
        addDumpParameters(p);
        const bd::Result r = planner.solve({map, s.start, s.goal, p}, bd::StopCondition::never());
        std::printf("%s %s %s", fill, s.describe().c_str(), bd::toString(r.status));
        for (const bd::Point2& q : r.path)
          std::printf(" %.17g,%.17g", q.x, q.y);
        // After the points (compare-paths.sh does not ask for them).
        if (std::getenv("BULLDOZER_DUMP_DIAGNOSTICS"))
          for (const auto& [name, value] : r.diagnostics)
            std::printf(" %s=%g", name.c_str(), value);
        std::printf("\n");
      }
  }
  for (int a = 2; a < argc; ++a) {
    const bd::LoadedMap m = bd::loadMap(argv[a]);
    auto map = std::make_shared<const bd::OccupancyGrid>(m.grid);
    for (const char* fill : {"paper", "flood"})
      for (const char* radius : {"0", "0.05"}) {
        bd::BulldozerPlanner planner;
        bd::ParameterSet p;
        p.set("fill", fill);
        p.set("robot-radius", radius);
        addDumpParameters(p);
        const bd::Result r = planner.solve({map, *m.start, *m.goal, p}, bd::StopCondition::never());
        std::printf("%s %s radius %s %s", fill, argv[a], radius, bd::toString(r.status));
        for (const bd::Point2& q : r.path)
          std::printf(" %.17g,%.17g", q.x, q.y);
        std::printf("\n");
      }
  }
  return 0;
}
