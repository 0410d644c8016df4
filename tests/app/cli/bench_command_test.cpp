// SPDX-License-Identifier: MIT
// `bulldozer bench`, run as a user runs it: the built executable, its stdout and exit code.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "planner/registry/planner_registry.h"
#include "tests/support/build_tree.h"
#include "tests/support/cli_runner.h"

namespace {

using bd::test::CliRun;

CliRun bulldozer(const std::string& arguments) {
  return bd::test::runBulldozerLine(arguments);
}

const std::string kMaps = bd::test::sourceDir() + "/maps";

// The cells of the first Markdown row that starts with "| map | technique | parameter |".
std::vector<std::string> findRow(const std::string& table, const std::string& map,
                                 const std::string& technique, const std::string& parameter) {
  std::istringstream lines(table);
  for (std::string line; std::getline(lines, line);) {
    std::vector<std::string> cells;
    std::istringstream parts(line);
    for (std::string cell; std::getline(parts, cell, '|');) {
      const auto a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
      cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
    }
    if (cells.size() > 4 && cells[1] == map && cells[2] == technique && cells[3] == parameter)
      return {cells.begin() + 1, cells.end()};
  }
  return {};
}

TEST(BenchCommand, PaperTableHasEveryTechniqueAndTheGridMethodsSolveMap4) {
  const std::string csv = testing::TempDir() + "bench_paper.csv";
  const std::string json = testing::TempDir() + "bench_paper.json";
  const CliRun run = bulldozer("bench paper --runs 1 --timeout 20 --maps " + kMaps + " --csv " +
                               csv + " --json " + json);
  ASSERT_EQ(run.exitCode, 0) << run.out;
  const bool haveBulldozer = bd::makePlanner("bulldozer") != nullptr;
  for (const char* map : {"map1", "map2", "map3", "map4"}) {
    for (const auto& [technique, parameter] :
         std::vector<std::pair<std::string, std::string>>{{"Bulldozer", "s=5, paper"},
                                                          {"Bulldozer", "s=10, flood"},
                                                          {"Bulldozer", "s=15, paper"},
                                                          {"A*", "native"},
                                                          {"PRM", "150 samples"},
                                                          {"PRM", "250 samples"},
                                                          {"RRT", "default"},
                                                          {"RRT-Connect", "default"},
                                                          {"RRT*", "1000 iterations"},
                                                          {"Adaptive APF", "5%"},
                                                          {"Adaptive APF", "15%"},
                                                          {"Fluid", "tol 1e-6"},
                                                          {"APF", "default"}}) {
      const auto row = findRow(run.out, map, technique, parameter);
      ASSERT_FALSE(row.empty()) << map << " " << technique << " " << parameter;
      if (technique == "Bulldozer" && haveBulldozer) {
        EXPECT_EQ(row[3], "1/1") << map << " " << parameter;
      }
    }
  }
  EXPECT_EQ(findRow(run.out, "map4", "A*", "native")[3], "1/1");
  EXPECT_EQ(findRow(run.out, "map4", "A*", "250")[3], "1/1");
  EXPECT_EQ(findRow(run.out, "map4", "Fluid", "tol 1e-4")[3], "1/1");
  EXPECT_EQ(findRow(run.out, "map4", "Fluid", "tol 1e-8")[3], "1/1");
  // The standard APF is trapped in map 4's U, and the table says where.
  const auto apf = findRow(run.out, "map4", "APF", "default");
  EXPECT_EQ(apf[3], "0/1");
  EXPECT_NE(apf.back().find("LocalMinimum at ("), std::string::npos) << apf.back();
  EXPECT_NE(run.out.find("#### Headline"), std::string::npos);

  std::ifstream jsonFile(json);
  ASSERT_TRUE(jsonFile.good());
  const auto parsed = nlohmann::json::parse(jsonFile);
  EXPECT_EQ(parsed["mode"], "paper");
  ASSERT_EQ(parsed["tables"].size(), haveBulldozer ? 3u : 2u);  // headline, [phases], all rows
  EXPECT_EQ(parsed["tables"].back()["rows"].size(), 4u * 23u);  // 23 variants on each map
  std::ifstream csvFile(csv);
  std::string header;
  std::getline(csvFile, header);
  EXPECT_EQ(header.rfind("table,Map,Versus", 0), 0u) << header;
}

TEST(BenchCommand, BadInputExitsWithOne) {
  EXPECT_EQ(bulldozer("bench").exitCode, 1);
  EXPECT_EQ(bulldozer("bench nonsense").exitCode, 1);
  EXPECT_EQ(bulldozer("bench movingai").exitCode, 1);
  EXPECT_EQ(bulldozer("bench movingai /nonexistent.scen").exitCode, 1);
  EXPECT_EQ(bulldozer("bench paper --runs 0 --maps " + kMaps).exitCode, 1);
  EXPECT_EQ(bulldozer("bench paper --timeout -3 --maps " + kMaps).exitCode, 1);
  EXPECT_EQ(bulldozer("bench paper --maps /nonexistent").exitCode, 1);
  EXPECT_EQ(bulldozer("bench paper --bogus").exitCode, 1);
  EXPECT_EQ(bulldozer("bench --help").exitCode, 0);
}

TEST(BenchCommand, MovingAiSampleOnAMapTheTestMakes) {
  // A 12x8 map with a wall, and four queries whose optimal lengths are known by hand.
  const std::string dir = testing::TempDir();
  {
    std::ofstream map(dir + "bench_small.map");
    map << "type octile\nheight 8\nwidth 12\nmap\n";
    for (int r = 0; r < 8; ++r) {
      std::string row(12, '.');
      if (r < 6)
        row[6] = '@';
      map << row << "\n";
    }
    std::ofstream scen(dir + "bench_small.map.scen");
    scen << "version 1\n";
    // Row 7 is free: 11 straight; around the wall's foot: down 6, across 2, up 6 = 14 (a
    // diagonal past the wall's last cell would cut its corner); 3 diagonals: 3 sqrt 2.
    scen << "0\tbench_small.map\t12\t8\t0\t0\t3\t0\t3.00000000\n";
    scen << "1\tbench_small.map\t12\t8\t0\t7\t11\t7\t11.00000000\n";
    scen << "1\tbench_small.map\t12\t8\t5\t0\t7\t0\t14.00000000\n";
    scen << "2\tbench_small.map\t12\t8\t0\t0\t3\t3\t4.24264069\n";
  }
  const CliRun run = bulldozer("bench movingai " + dir +
                               "bench_small.map.scen --sample 0 --runs 1 "
                               "--planners astar,rrt-connect");
  ASSERT_EQ(run.exitCode, 0) << run.out;
  EXPECT_NE(run.out.find("| astar | 4 | 100.0% | 1.0000 | 1.0000 |"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("to 1e-6 on 4 of 4 solved queries"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("| rrt-connect | 4 | 100.0% |"), std::string::npos) << run.out;
}

}  // namespace
