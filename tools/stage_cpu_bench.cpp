// SPDX-License-Identifier: MIT
// Dev program, not a test: the warm plan's thread CPU time with the default stages against
// --stages paper, in one process, the two interleaved run by run, so that a loaded machine (other
// processes taking the cores) moves both alike; `bulldozer bench` measures wall time, which on a
// shared machine mostly measures the others. Maps: map4 resized (nearest neighbour, as bench
// scaling) to the sizes given, maps/warehouse.yaml (the size 'warehouse'), and the Moving AI .scen
// files given (every k-th query).
//   bulldozer_stage_cpu_bench RUNS SIZES [FILE.scen ...]   (e.g. 7 1000,4000,warehouse)
// BULLDOZER_BENCH_SET="name=value,..." adds planner parameters to the defaults' side (e.g.
// reroute=true), not to --stages paper's.
// Prints per map: the medians over its queries of the per-query median CPU ms, and their ratio.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "planner/bulldozer/bulldozer_planner.h"
#include "planner/map/map_io.h"
#include "planner/map/movingai_io.h"

namespace {

double cpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty()      ? NAN
         : v.size() % 2 ? v[v.size() / 2]
                        : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

struct Query {
  bd::Point2 start, goal;
};

struct Case {
  std::string name;
  std::shared_ptr<const bd::OccupancyGrid> map;
  std::vector<Query> queries;
};

Case scaled(const bd::LoadedMap& base, int size) {
  const bd::OccupancyGrid& g = base.grid;
  const double f = static_cast<double>(size) / std::max(g.width(), g.height());
  const int w = std::max(1, static_cast<int>(std::lround(g.width() * f)));
  const int h = std::max(1, static_cast<int>(std::lround(g.height() * f)));
  bd::OccupancyGrid out(w, h, g.resolution() / f, g.origin());
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c)
      out.setState(c, r,
                   g.state(std::min(g.width() - 1, static_cast<int>(c / f)),
                           std::min(g.height() - 1, static_cast<int>(r / f))));
  auto inside = [&](bd::Point2 p) {
    const bd::Point2 q = p * f;
    return bd::Point2{std::floor(q.x) + 0.5, std::floor(q.y) + 0.5};
  };
  return {"map4@" + std::to_string(size),
          std::make_shared<const bd::OccupancyGrid>(out),
          {{inside(*base.start), inside(*base.goal)}}};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s RUNS SIZES [FILE.scen ...]\n", argv[0]);
    return 1;
  }
  const int runs = std::atoi(argv[1]);
  std::vector<Case> cases;
  const bd::LoadedMap map4 = bd::loadMap("maps/map4.yaml");
  std::stringstream sizes(argv[2]);
  for (std::string s; std::getline(sizes, s, ',');) {
    if (s != "warehouse") {
      cases.push_back(scaled(map4, std::stoi(s)));
      continue;
    }
    const bd::LoadedMap warehouse = bd::loadMap("maps/warehouse.yaml");
    cases.push_back({"warehouse",
                     std::make_shared<const bd::OccupancyGrid>(warehouse.grid),
                     {{*warehouse.start, *warehouse.goal}}});
  }
  for (int a = 3; a < argc; ++a) {
    const std::string scen = argv[a];
    const auto all = bd::loadMovingAiScenarios(scen);
    const std::string mapPath = scen.substr(0, scen.size() - std::string(".scen").size());
    Case c{mapPath.substr(mapPath.find_last_of('/') + 1),
           std::make_shared<const bd::OccupancyGrid>(bd::loadMovingAiMap(mapPath).grid),
           {}};
    for (std::size_t k = 0; k < all.size(); k += std::max<std::size_t>(1, all.size() / 20))
      c.queries.push_back({all[k].start, all[k].goal});
    cases.push_back(std::move(c));
  }
  for (const Case& c : cases) {
    bd::BulldozerPlanner planner;
    std::vector<double> full, paper;
    for (const Query& q : c.queries) {
      bd::ParameterSet fullSet, paperSet;
      if (const char* env = std::getenv("BULLDOZER_BENCH_SET")) {
        std::stringstream list(env);
        for (std::string item; std::getline(list, item, ',');)
          if (const auto eq = item.find('='); eq != std::string::npos)
            fullSet.set(item.substr(0, eq), item.substr(eq + 1));
      }
      paperSet.set("stages", "paper");
      planner.solve({c.map, q.start, q.goal, fullSet}, bd::StopCondition::never());  // cold
      std::vector<double> f, p;
      for (int i = 0; i < runs; ++i)
        for (int variant = 0; variant < 2; ++variant) {
          const double t0 = cpuMs();
          const bd::Result r = planner.solve({c.map, q.start, q.goal, variant ? paperSet : fullSet},
                                             bd::StopCondition::never());
          (variant ? p : f).push_back(cpuMs() - t0);
          if (std::getenv("BULLDOZER_BENCH_DIAG") && i == 0 && variant == 0) {
            for (const auto& [k, v] : r.diagnostics)
              std::printf("  %s %g\n", k.c_str(), v);
            for (const auto& t : r.timings)
              std::printf("  time %s %g\n", t.phase.c_str(), t.ms);
          }
        }
      full.push_back(median(f));
      paper.push_back(median(p));
    }
    std::printf("%-22s %3zu queries  full %8.3f ms  paper %8.3f ms  ratio %.3f\n", c.name.c_str(),
                c.queries.size(), median(full), median(paper), median(full) / median(paper));
    std::fflush(stdout);
  }
  return 0;
}
