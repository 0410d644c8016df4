// SPDX-License-Identifier: MIT
// Runs the built `bulldozer bulldoze` as a user would and checks what it writes.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/support/build_tree.h"
#include "tests/support/cli_runner.h"

namespace {

namespace fs = std::filesystem;

using bd::test::CliRun;
using bd::test::readText;

fs::path scratch() {
  return bd::test::scratchDir("bulldoze_test");
}

CliRun bulldoze(const std::string& args) {
  return bd::test::runBulldozerLine("bulldoze " + args);
}

std::string map4() {
  return bd::test::sourceDir() + "/maps/map4.yaml";
}

int lines(const std::string& s) {
  int n = 0;
  for (char c : s)
    n += c == '\n';
  return n;
}

TEST(BulldozeCommand, Map4TraceStartsAtBlock55WithTheGoalInBlock85) {
  const fs::path dir = scratch();
  for (const char* conn : {"geometric", "free"}) {
    const fs::path trace = dir / (std::string(conn) + ".json");
    const CliRun r =
        bulldoze("--map '" + map4() + "' --block 10 --connectivity " + conn + " --trace '" +
                 trace.string() + "' --blocks-before '" + (dir / "before.csv").string() +
                 "' --blocks-after '" + (dir / "after.csv").string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("block 85"), std::string::npos) << r.out;
    const auto j = nlohmann::json::parse(readText(trace));
    EXPECT_EQ(j["blocks"]["rows"], 10);
    EXPECT_EQ(j["blocks"]["cols"], 10);
    EXPECT_EQ(j["blocks"]["size"], 10);
    EXPECT_EQ(j["blocks"]["goal"], 85);
    ASSERT_FALSE(j["iterations"].empty());
    const auto& first = j["iterations"][0];
    EXPECT_EQ(first["k"], 1);
    EXPECT_EQ(first["block"], 55);
    EXPECT_GT(first["after"].get<double>(), first["before"].get<double>());
    // Block 55 was lower than each of its neighbours (the paper's figure).
    const double before = first["before"];
    for (const auto& [id, v] : first["neighbours"].items())
      EXPECT_LT(before, v.get<double>()) << id;
    if (std::string(conn) == "geometric") {
      std::vector<std::string> ids;
      for (const auto& [id, v] : first["neighbours"].items())
        ids.push_back(id);
      std::sort(ids.begin(), ids.end());
      EXPECT_EQ(ids, (std::vector<std::string>{"44", "45", "46", "54", "56", "64", "65", "66"}));
    }
    int k = 0;
    for (const auto& e : j["iterations"])
      EXPECT_EQ(e["k"], ++k);
    EXPECT_TRUE(j["unreachable"].empty());
    // The CSVs: a comment line, then 10 rows of 10 values; block 55 is row 6, column 5.
    const std::string csv = readText(dir / "before.csv");
    EXPECT_EQ(lines(csv), 11);
    std::istringstream rows(csv);
    std::string line;
    std::getline(rows, line);
    for (int r = 0; r < 6; ++r)
      std::getline(rows, line);
    std::istringstream cells(line);
    std::string cell;
    for (int c = 0; c < 5; ++c)
      std::getline(cells, cell, ',');
    EXPECT_NEAR(std::stod(cell), before, 1e-3);
    std::istringstream after(readText(dir / "after.csv"));
    std::getline(after, line);
    for (int r = 0; r < 6; ++r)
      std::getline(after, line);
    std::istringstream acells(line);
    for (int c = 0; c < 5; ++c)
      std::getline(acells, cell, ',');
    EXPECT_GT(std::stod(cell), before + 1.0);
  }
}

TEST(BulldozeCommand, FloodStrategyAndAnExplicitGoal) {
  const fs::path dir = scratch();
  const CliRun r = bulldoze("--map '" + map4() + "' --fill flood --goal 45.5,85.5 --trace '" +
                            (dir / "t.json").string() + "'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(readText(dir / "t.json"));
  EXPECT_EQ(j["fill"], "flood");
  ASSERT_FALSE(j["iterations"].empty());
  // The flood enters the U from its exit (block 15 first) and raises the floor, block 55, too.
  bool raised55 = false;
  for (const auto& e : j["iterations"])
    raised55 = raised55 || e["block"] == 55;
  EXPECT_TRUE(raised55);
}

// The published ramp: map4 with V1 = 1000 gives the paper's 1000, 997.5, 996.0 and ends (exit 0);
// on maps/narrow_gap it cycles: exit 2, one line on stderr, and the trace says where.
TEST(BulldozeCommand, LiteralRampGivesThePapersValuesAndReportsItsCycle) {
  const fs::path dir = scratch();
  CliRun r = bulldoze("--map '" + map4() + "' --fill literal --ramp-top 1000 --trace '" +
                      (dir / "t.json").string() + "'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto j = nlohmann::json::parse(readText(dir / "t.json"));
  EXPECT_EQ(j["fill"], "literal");
  ASSERT_GE(j["iterations"].size(), 3u);
  EXPECT_EQ(j["iterations"][0]["after"], 1000.0);
  EXPECT_EQ(j["iterations"][1]["after"], 997.5);
  EXPECT_EQ(j["iterations"][2]["after"], 996.0);
  EXPECT_FALSE(j.contains("cycle"));

  const std::string gap = bd::test::sourceDir() + "/maps/narrow_gap.yaml";
  r = bulldoze("--map '" + gap + "' --fill literal --trace '" + (dir / "c.json").string() + "'");
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("the literal ramp cycles at iteration"), std::string::npos) << r.err;
  j = nlohmann::json::parse(readText(dir / "c.json"));
  ASSERT_TRUE(j.contains("cycle"));
  const int iteration = j["cycle"]["iteration"].get<int>();
  EXPECT_EQ(iteration, int(j["iterations"].size()) + 1);
  const int raisedAt = j["cycle"]["raised_at"].get<int>();
  ASSERT_GE(raisedAt, 1);
  EXPECT_EQ(j["iterations"][raisedAt - 1]["node"], j["cycle"]["node"]);
  EXPECT_NE(r.err.find("iteration " + std::to_string(iteration)), std::string::npos) << r.err;
}

// Map 3 at s = 10 has blocks cut by walls: their further parts are nodes after the row-major ids,
// listed in the trace, named in the events and in the CSV, and the stepper says which part rose.
TEST(BulldozeCommand, BlocksCutByWallsAreListedAsParts) {
  const fs::path dir = scratch();
  const std::string map3 = bd::test::sourceDir() + "/maps/map3.yaml";
  const CliRun r = bulldoze("--map '" + map3 + "' --trace '" + (dir / "t.json").string() +
                            "' --blocks-after '" + (dir / "after.csv").string() + "'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("blocks cut by walls"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(readText(dir / "t.json"));
  const int count = j["blocks"]["rows"].get<int>() * j["blocks"]["cols"].get<int>();
  const auto& parts = j["blocks"]["parts"];
  ASSERT_FALSE(parts.empty());
  EXPECT_EQ(j["blocks"]["nodes"].get<int>(), count + static_cast<int>(parts.size()));
  std::map<int, int> blockOfPart;
  for (const auto& p : parts) {
    EXPECT_GT(p["node"].get<int>(), count);
    EXPECT_LE(p["block"].get<int>(), count);
    blockOfPart[p["node"].get<int>()] = p["block"].get<int>();
  }
  int partEvent = 0;
  for (const auto& e : j["iterations"]) {
    const int node = e["node"].get<int>(), block = e["block"].get<int>();
    if (node <= count) {
      EXPECT_EQ(node, block);
    } else {
      ASSERT_TRUE(blockOfPart.count(node)) << node;
      EXPECT_EQ(blockOfPart[node], block);
      if (!partEvent)
        partEvent = e["k"].get<int>();
    }
  }
  ASSERT_GT(partEvent, 0) << "map 3 raises a part of a cut block";
  const std::string csv = readText(dir / "after.csv");
  EXPECT_NE(csv.find("# node " + std::to_string(parts[0]["node"].get<int>()) +
                     ": another part of block " + std::to_string(parts[0]["block"].get<int>())),
            std::string::npos)
      << csv;
  const CliRun step = bulldoze("--map '" + map3 + "' --trace '" + (dir / "t2.json").string() +
                               "' --step " + std::to_string(partEvent));
  ASSERT_EQ(step.exitCode, 0) << step.err;
  EXPECT_NE(step.out.find("(its part node"), std::string::npos) << step.out;
}

TEST(BulldozeCommand, BadInputExitsOneWithOneLine) {
  const fs::path dir = scratch();
  const std::string t = " --trace '" + (dir / "t.json").string() + "'";
  const CliRun missing = bulldoze("--map '" + (dir / "nope.yaml").string() + "'" + t);
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_EQ(lines(missing.err), 1) << missing.err;
  EXPECT_NE(missing.err.find("nope.yaml"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(dir / "t.json"));
  for (const std::string& bad :
       {std::string("--block 0"), std::string("--fill magic"), std::string("--connectivity rook"),
        std::string("--goal 500,5"), std::string("--goal x")}) {
    const CliRun r = bulldoze("--map '" + map4() + "' " + bad + t);
    EXPECT_EQ(r.exitCode, 1) << bad;
    EXPECT_EQ(lines(r.err), 1) << bad << ": " << r.err;
  }
  const CliRun noTrace = bulldoze("--map '" + map4() + "'");
  EXPECT_EQ(noTrace.exitCode, 1);
  EXPECT_NE(noTrace.err.find("--trace"), std::string::npos);
  const CliRun help = bulldoze("--help");
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_NE(help.out.find("--connectivity"), std::string::npos);
}

TEST(BulldozeCommand, GoalInAnObstacleIsBadInput) {
  const fs::path dir = scratch();
  // map4's U: its bottom wall runs through y ~ 62 at x = 45.
  const CliRun r = bulldoze("--map '" + map4() + "' --goal 31.5,40.5 --trace '" +
                            (dir / "t.json").string() + "'");
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("obstacle"), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
}

// Stepping through the trace on the command line: --step K prints the window around the block
// raised at step K with the values of that step; --interactive walks forward and back from stdin.
TEST(BulldozeCommand, StepPrintsTheBlockRaisedAtThatStep) {
  const fs::path dir = scratch();
  const std::string t = " --trace '" + (dir / "t.json").string() + "'";
  const CliRun r = bulldoze("--map '" + map4() + "' --step 1" + t);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(readText(dir / "t.json"));
  const auto& first = j["iterations"][0];
  char expected[128];
  std::snprintf(expected, sizeof expected, "Step 1 of %zu: block 55 raised %.1f -> %.1f",
                j["iterations"].size(), first["before"].get<double>(),
                first["after"].get<double>());
  EXPECT_NE(r.out.find(expected), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("55*"), std::string::npos) << r.out;  // the raised block is marked

  const CliRun before = bulldoze("--map '" + map4() + "' --step 0" + t);
  ASSERT_EQ(before.exitCode, 0) << before.err;
  EXPECT_NE(before.out.find("Step 0 of"), std::string::npos) << before.out;
  EXPECT_NE(before.out.find("85G"), std::string::npos) << before.out;  // centred on the goal

  const CliRun past = bulldoze("--map '" + map4() + "' --step 100000" + t);
  EXPECT_EQ(past.exitCode, 1);
  EXPECT_EQ(lines(past.err), 1) << past.err;
  EXPECT_NE(past.err.find("--step"), std::string::npos) << past.err;
}

TEST(BulldozeCommand, InteractiveStepsForwardAndBack) {
  const fs::path dir = scratch();
  const CliRun r =
      bd::test::runBulldozerLine("bulldoze --map '" + map4() + "' --interactive --trace '" +
                                     (dir / "t.json").string() + "' 2>&1",
                                 "n\nn\np\nl\nf\nbogus\nq\n");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const std::string& out = r.out;
  const auto j = nlohmann::json::parse(readText(dir / "t.json"));
  const std::size_t n = j["iterations"].size();
  ASSERT_GE(n, 2u);
  // The order of the views: 0, 1, 2, back to 1, last, first again.
  const std::string views[] = {
      "Step 0 of", "Step 1 of", "Step 2 of", "Step 1 of", "Step " + std::to_string(n) + " of",
      "Step 0 of"};
  std::size_t at = 0;
  for (const std::string& v : views) {
    at = out.find(v, at);
    ASSERT_NE(at, std::string::npos) << "missing " << v << " in order:\n" << out;
    ++at;
  }
  EXPECT_NE(out.find("unknown command 'bogus'"), std::string::npos);
}

}  // namespace
