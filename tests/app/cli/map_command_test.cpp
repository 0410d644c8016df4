// SPDX-License-Identifier: MIT
// `bulldozer map`, run as a user runs it: the built binary, its exit code, stdout and stderr.
#include <gtest/gtest.h>
#include <unistd.h>

#include <QProcess>
#include <filesystem>

#include "planner/map/inflation.h"
#include "planner/map/map_io.h"
#include "tests/support/build_tree_qt.h"
#include "tests/support/cli_runner.h"

namespace bd {
namespace {

using namespace bd::test;  // CliRun, runBulldozer, contains, ... (cli_runner.h)

const QString kMap4 = test::qSourcePath("maps/map4.yaml");

TEST(MapCommand, SummarisesAMap) {
  const CliRun r = runBulldozer({"map", "--map", kMap4});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "100 x 100 px, 0.05 m/px")) << r.out;
  EXPECT_TRUE(contains(r.out, "start:      45.5, 8.5 px")) << r.out;
  EXPECT_TRUE(r.err.empty());
}

TEST(MapCommand, InflatesAndSaves) {
  const auto out = std::filesystem::temp_directory_path() /
                   ("bd_map_command_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(out);
  std::filesystem::create_directories(out);
  const std::string saved = (out / "m4.yaml").string();
  const CliRun r = runBulldozer({"map", "--map", kMap4, "--inflate", "0.15", "--goal", "50,90",
                                 "--save", QString::fromStdString(saved)});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const LoadedMap original = loadMap(kMap4.toStdString());
  const LoadedMap back = loadMap(saved);
  EXPECT_EQ(back.grid, inflate(original.grid, 0.15));
  EXPECT_EQ(back.start, original.start);
  EXPECT_EQ(back.goal, (Point2{50, 90}));
  std::filesystem::remove_all(out);
}

TEST(MapCommand, BadInputExitsWithOneLineNamingIt) {
  CliRun r = runBulldozer({"map", "--map", "/nonexistent/m.yaml"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_TRUE(contains(r.err, "/nonexistent/m.yaml")) << r.err;
  EXPECT_EQ(lineCount(r.err), 1);
  r = runBulldozer({"map", "--map", kMap4, "--inflate", "-1"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_TRUE(contains(r.err, "--inflate")) << r.err;
  r = runBulldozer({"map"});
  EXPECT_EQ(r.exitCode, 1);
  r = runBulldozer({"map", "--help"});
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_TRUE(contains(r.out, "--inflate"));
}

}  // namespace
}  // namespace bd
