// SPDX-License-Identifier: MIT
// Every bad input of README "Bad input", given to the built `bulldozer` as a user gives it: exit
// code 1 and exactly one line on stderr naming the file or option and the problem. And saves that
// fail (a full disk, a read-only folder, a folder that vanished): exit 1, one line, the old file
// byte for byte.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <QProcess>
#include <QProcessEnvironment>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "planner/map/map_io.h"
#include "tests/support/build_tree_qt.h"
#include "tests/support/cli_runner.h"
#include "tests/support/unprivileged.h"

namespace bd {
namespace {

namespace fs = std::filesystem;
using namespace bd::test;  // CliRun, runBulldozer, contains, ... (cli_runner.h)

const std::string kMap4 = test::sourcePath("maps/map4.yaml");

struct RunOptions {
  bool asNobody = false;  // run the child as nobody when the test runs as root
  bool fullDisk = false;  // BULLDOZER_TEST_FULL_DISK=1 (planner/map/atomic_file.h)
};

CliRun run(const QStringList& arguments, RunOptions options = {}) {
  QProcess p;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  if (options.fullDisk)
    env.insert("BULLDOZER_TEST_FULL_DISK", "1");
  p.setProcessEnvironment(env);
  if (options.asNobody && ::geteuid() == 0) {
    p.setChildProcessModifier([] {
      if (::setgid(kNobody) != 0 || ::setuid(kNobody) != 0)
        ::_exit(99);
    });
  }
  p.start(test::qPath(test::cliProgram()), arguments);
  CliRun r;
  if (!p.waitForStarted(30000) || !p.waitForFinished(120000)) {
    p.kill();
    p.waitForFinished();
    r.err = "did not run or timed out";
    return r;
  }
  if (p.exitStatus() == QProcess::NormalExit)
    r.exitCode = p.exitCode();
  r.out = p.readAllStandardOutput().toStdString();
  r.err = p.readAllStandardError().toStdString();
  return r;
}

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    m_dir = scratchDir("bd_bad_input");
    fs::permissions(m_dir, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                               fs::perms::others_read | fs::perms::others_exec);
  }
  void TearDown() override {
    std::error_code ec;
    fs::permissions(m_dir, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(m_dir, ec);
  }
  QString file(const std::string& name) const { return QString::fromStdString(path(name)); }
  std::string path(const std::string& name) const { return (m_dir / name).string(); }
  void write(const std::string& name, const std::string& bytes) const {
    fs::create_directories(fs::path(path(name)).parent_path());
    std::ofstream(path(name), std::ios::binary) << bytes;
  }
  // A scenario on map4 with extra YAML lines.
  void scenario(const std::string& name, const std::string& extra) const {
    write(name, "map: " + kMap4 + "\n" + extra);
  }

  // Exit 1, exactly one line on stderr, and that line says each of `parts`.
  static void expectRefused(const CliRun& r, const std::vector<std::string>& parts,
                            const std::string& what) {
    EXPECT_EQ(r.exitCode, 1) << what << ": " << r.err << r.out;
    EXPECT_EQ(lineCount(r.err), 1) << what << ": " << r.err;
    for (const auto& part : parts)
      EXPECT_TRUE(contains(r.err, part)) << what << ": '" << part << "' not in: " << r.err;
  }

  fs::path m_dir;
};

// A blocked pixel centre of map4, found by scanning the map as loaded (not by the CLI).
Point2 blockedPointOfMap4() {
  const LoadedMap m = loadMap(kMap4);
  for (int r = 0; r < m.grid.height(); ++r)
    for (int c = 0; c < m.grid.width(); ++c)
      if (m.grid.state(c, r) == CellState::Occupied)
        return {c + 0.5, r + 0.5};
  ADD_FAILURE() << "map4 has no obstacle";
  return {};
}

TEST_F(BadInput, FilesThatAreEmptyTruncatedZeroSizedOrHuge) {
  write("empty.yaml", "");
  write("empty.png", "");
  write("zero.pgm", "P5\n0 0\n255\n");
  write("cut.pgm", "P5\n30 20\n255\n" + std::string(100, '\xff'));
  write("huge.pgm", "P5\n100000 100000\n255\n");
  write("huge.map", "type octile\nheight 100000\nwidth 100000\nmap\n");
  cv::Mat ok(20, 30, CV_8UC1, cv::Scalar(255));
  std::vector<unsigned char> png;
  cv::imencode(".png", ok, png);
  write("cut.png", std::string(png.begin(), png.begin() + png.size() / 2));
  const std::pair<std::string, std::string> cases[] = {
      {"empty.yaml", "found an empty file"},
      {"empty.png", "image file is empty"},
      {"zero.pgm", "0x0 pixels (empty)"},
      {"cut.pgm", "truncated"},
      {"cut.png", "not a readable PNG image (truncated: the file ends inside its"},
      {"huge.pgm", "100000x100000 map is larger than the limit"},
      {"huge.map", "larger than the map limit"},
  };
  for (const auto& [name, message] : cases) {
    expectRefused(run({"plan", "--map", file(name)}), {path(name), message}, name);
    expectRefused(run({"map", "--map", file(name)}), {path(name), message}, "map " + name);
  }
}

TEST_F(BadInput, ScenarioParametersThatAreNanInfiniteNegativeOrTooLarge) {
  const std::pair<std::string, std::string> cases[] = {
      {"parameters:\n  block: nan\n", "parameters: block: 'nan' is not a number"},
      {"parameters:\n  block: .inf\n", "parameters: block: '.inf' is not a number"},
      {"parameters:\n  sigma: inf\n", "parameters: sigma: 'inf' is not a number"},
      {"parameters:\n  robot-radius: -1\n", "parameters: robot-radius: -1 is below the minimum 0"},
      {"parameters:\n  population: -5\n", "parameters: population: -5 is below the minimum"},
      {"parameters:\n  block: 200\n", "parameters: block: 200 px is larger than the 100x100 map"},
      {"parameters:\n  block: [1, 2]\n", "parameters.block: expected text, found a list"},
  };
  int k = 0;
  for (const auto& [yaml, message] : cases) {
    std::string name = std::to_string(k++);  // (GCC 12 warns falsely about "s" + std::string)
    name += "_s.yaml";
    scenario(name, yaml);
    expectRefused(run({"plan", "--map", file(name)}), {path(name), message}, yaml);
  }
}

TEST_F(BadInput, ABlockLargerThanTheMap) {
  expectRefused(run({"plan", "--map", QString::fromStdString(kMap4), "--block", "101"}),
                {"--block: 101 px is larger than the 100x100 map"}, "plan --block 101");
  expectRefused(run({"bulldoze", "--map", QString::fromStdString(kMap4), "--block", "500",
                     "--trace", file("t.json")}),
                {"--block: 500 px is larger than the 100x100 map"}, "bulldoze --block 500");
  EXPECT_FALSE(fs::exists(path("t.json")));
  // A block as large as the map is one block: allowed.
  EXPECT_EQ(run({"plan", "--map", QString::fromStdString(kMap4), "--block", "100"}).exitCode, 0);
}

TEST_F(BadInput, StartOrGoalOutsideTheMapInAnObstacleOrEqual) {
  const QString map4 = QString::fromStdString(kMap4);
  const Point2 blocked = blockedPointOfMap4();
  const QString b = QString("%1,%2").arg(blocked.x).arg(blocked.y);
  expectRefused(run({"plan", "--map", map4, "--start", "500,3"}),
                {"--start: 500,3 lies outside the 100x100 map"}, "start outside");
  expectRefused(run({"plan", "--map", map4, "--goal", "-1,50"}), {"--goal: -1,50 lies outside"},
                "goal outside");
  expectRefused(run({"plan", "--map", map4, "--start", b}),
                {"--start: " + b.toStdString(), "lies in an obstacle of", kMap4}, "start blocked");
  expectRefused(run({"plan", "--map", map4, "--goal", b}), {"--goal", "lies in an obstacle"},
                "goal blocked");
  expectRefused(run({"bulldoze", "--map", map4, "--goal", b, "--trace", file("t.json")}),
                {"--goal", "lies in an obstacle"}, "bulldoze goal blocked");
  expectRefused(run({"plan", "--map", map4, "--start", "45.5,8.5", "--goal", "45.5,8.5"}),
                {"the goal 45.5,8.5 equals the start: nothing to plan"}, "start == goal");
  // In a scenario file: outside is the reader's error, in an obstacle the CLI's.
  scenario("out.yaml", "start: [120, 5]\n");
  expectRefused(run({"plan", "--map", file("out.yaml")}),
                {path("out.yaml"), "start: [120, 5] lies outside the 100x100 map"}, "scenario");
  scenario("in.yaml",
           "goal: [" + std::to_string(blocked.x) + ", " + std::to_string(blocked.y) + "]\n");
  expectRefused(run({"plan", "--map", file("in.yaml")}),
                {"the map's default goal", "lies in an obstacle of", path("in.yaml")}, "default");
  scenario("same.yaml", "start: [45.5, 8.5]\ngoal: [45.5, 8.5]\n");
  expectRefused(run({"plan", "--map", file("same.yaml")}), {"equals the start"}, "same");
  // Free but within the robot's radius of an obstacle stays the planner's answer (exit 2).
  EXPECT_EQ(run({"plan", "--map", map4, "--robot-radius", "50"}).exitCode, 2);
}

TEST_F(BadInput, UnreadableFilesDirectoriesAndMissingImages) {
  write("locked.yaml", "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n");
  fs::permissions(path("locked.yaml"), fs::perms::none);
  expectRefused(run({"plan", "--map", file("locked.yaml")}, {.asNobody = true}),
                {path("locked.yaml"), "Permission denied"}, "unreadable");
  fs::create_directories(path("folder.yaml"));
  expectRefused(run({"plan", "--map", file("folder.yaml")}),
                {path("folder.yaml"), "is a directory"}, "directory");
  expectRefused(run({"plan", "--map", QString::fromStdString(m_dir.string())}), {"is a directory"},
                "directory");
  write("ros.yaml", "image: nope.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n");
  expectRefused(run({"plan", "--map", file("ros.yaml")}),
                {path("ros.yaml"), "image:", "nope.pgm: image file does not exist"}, "image");
  write("s.yaml", "map: missing.yaml\n");
  expectRefused(run({"plan", "--map", file("s.yaml")}),
                {path("s.yaml"), "map:", "missing.yaml: file does not exist"}, "scenario map");
  write("img.yaml", "map: missing.png\n");
  expectRefused(run({"plan", "--map", file("img.yaml")}), {"missing.png", "does not exist"},
                "scenario image");
}

TEST_F(BadInput, NonAsciiAndSpacesInPathsWorkAndAreNamedExactly) {
  const std::string dir = "Kärten mit Leerzeichen/日本 地図";
  fs::create_directories(path(dir));
  for (const char* f : {"map4.yaml", "map4.pgm"})
    fs::copy_file(test::sourcePath("maps/") + std::string(f), path(dir + "/" + f));
  const std::string good = path(dir + "/map4.yaml");
  const CliRun ok = run({"plan", "--map", QString::fromStdString(good), "--out",
                         QString::fromStdString(path(dir + "/päth out.csv"))});
  EXPECT_EQ(ok.exitCode, 0) << ok.err;
  EXPECT_TRUE(fs::exists(path(dir + "/päth out.csv")));
  write(dir + "/kaputt ö.yaml", "image: fehlt ä.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n");
  expectRefused(run({"plan", "--map", QString::fromStdString(path(dir + "/kaputt ö.yaml"))}),
                {path(dir + "/kaputt ö.yaml"), "fehlt ä.pgm: image file does not exist"},
                "non-ASCII");
}

TEST_F(BadInput, YamlWithDuplicateKeysOrTheWrongTypes) {
  const std::string image = test::sourcePath("maps/map4.pgm");
  write("twice.yaml", "image: " + image + "\nresolution: 0.05\norigin: [0, 0, 0]\nresolution: 1\n");
  write("type.yaml", "image: " + image + "\nresolution: [0.05]\norigin: [0, 0, 0]\n");
  write("negate.yaml", "image: " + image + "\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 2\n");
  scenario("twice_s.yaml", "goal: [50, 90]\ngoal: [60, 90]\n");
  scenario("type_s.yaml", "start: \"here\"\n");
  const std::pair<std::string, std::string> cases[] = {
      {"twice.yaml", "line 4: duplicate key 'resolution' (first on line 2)"},
      {"type.yaml", "resolution: expected a number, found a list"},
      {"negate.yaml", "negate: '2' is not 0, 1, true or false"},
      {"twice_s.yaml", "line 3: duplicate key 'goal' (first on line 2)"},
      {"type_s.yaml", "start: expected a list of 2 numbers, found 'here'"},
  };
  for (const auto& [name, message] : cases)
    expectRefused(run({"plan", "--map", file(name)}), {path(name), message}, name);
}

TEST_F(BadInput, APathCsvWithNanOrText) {
  const QString map4 = QString::fromStdString(kMap4);
  write("nan.csv", "x,y\n45.5,8.5\nnan,20\n");
  write("text.csv", "x,y\n45.5,8.5\nleft,right\n");
  write("inf.csv", "x,y\n45.5,8.5\n40,inf\n");
  for (const char* name : {"nan.csv", "text.csv", "inf.csv"}) {
    expectRefused(run({"track", "--map", map4, "--path", file(name)}), {path(name) + ":3"}, name);
  }
}

TEST_F(BadInput, AMissionFileOutWithoutADatum) {
  const QString map3 = test::qSourcePath("maps/map3.yaml");  // map4 has a datum
  for (const char* name : {"m.plan", "m.waypoints"}) {
    expectRefused(run({"plan", "--map", map3, "--out", file(name)}),
                  {"--out " + path(name) + ": ", "needs the map's geodetic datum", "--datum"},
                  name);
    EXPECT_FALSE(fs::exists(path(name)));
  }
}

TEST_F(BadInput, SixteenBitAndAlphaPngsAreMaps) {
  cv::Mat grey16(2, 3, CV_16UC1, cv::Scalar(65535));
  grey16.at<std::uint16_t>(1, 1) = 1000;  // dark: occupied
  ASSERT_TRUE(cv::imwrite(path("g16.png"), grey16));
  cv::Mat rgba(2, 3, CV_8UC4, cv::Scalar(0, 0, 0, 0));  // transparent black: free
  rgba.at<cv::Vec4b>(0, 0) = {0, 0, 0, 255};            // opaque black: occupied
  ASSERT_TRUE(cv::imwrite(path("rgba.png"), rgba));
  for (const char* name : {"g16.png", "rgba.png"}) {
    const CliRun r = run({"map", "--map", file(name)});
    EXPECT_EQ(r.exitCode, 0) << name << ": " << r.err;
    EXPECT_TRUE(contains(r.out, "3 x 2 px")) << r.out;
    EXPECT_TRUE(contains(r.out, "1 occupied")) << name << ": " << r.out;
  }
}

// ---- saves that fail -----------------------------------------------------------------------

TEST_F(BadInput, ASaveOntoAFullDiskFailsWithOneLineAndKeepsTheOldFile) {
  write("old.csv", "x,y\n1,2\n");
  write("old.json", "{}\n");
  const CliRun r = run({"plan", "--map", QString::fromStdString(kMap4), "--out", file("old.csv"),
                        "--report", file("old.json")},
                       {.fullDisk = true});
  expectRefused(r, {path("old.json"), "No space left on device"}, "full disk");
  EXPECT_EQ(readText(path("old.csv")), "x,y\n1,2\n");
  EXPECT_EQ(readText(path("old.json")), "{}\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(m_dir), fs::directory_iterator()), 2)
      << "no temporary file left";
  // bulldozer map --save writes YAML + PGM together: neither is replaced.
  const CliRun m = run({"map", "--map", QString::fromStdString(kMap4), "--save", file("old.csv")},
                       {.fullDisk = true});
  expectRefused(m, {"No space left on device"}, "map --save, full disk");
  EXPECT_EQ(readText(path("old.csv")), "x,y\n1,2\n");
}

TEST_F(BadInput, AMissionFileSaveOntoAFullDiskFailsWithOneLineAndKeepsTheOldFile) {
  for (const char* name : {"old.plan", "old.waypoints"}) {
    write(name, "old\n");
    const CliRun r = run({"plan", "--map", QString::fromStdString(kMap4), "--datum", "48.1,11.5",
                          "--out", file(name)},
                         {.fullDisk = true});
    expectRefused(r, {path(name), "No space left on device"}, name);
    EXPECT_EQ(readText(path(name)), "old\n");
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(m_dir), fs::directory_iterator()), 2)
      << "no temporary file left";
}

TEST_F(BadInput, ASaveIntoAReadOnlyFolderFailsWithOneLineAndKeepsTheOldFile) {
  write("ro/old.csv", "x,y\n1,2\n");
  fs::permissions(path("ro"), fs::perms::owner_read | fs::perms::owner_exec |
                                  fs::perms::group_read | fs::perms::group_exec |
                                  fs::perms::others_read | fs::perms::others_exec);
  const CliRun r =
      run({"plan", "--map", QString::fromStdString(kMap4), "--out", file("ro/old.csv")},
          {.asNobody = true});
  fs::permissions(path("ro"), fs::perms::owner_all, fs::perm_options::add);
  expectRefused(r, {path("ro/old.csv"), "Permission denied"}, "read-only");
  EXPECT_EQ(readText(path("ro/old.csv")), "x,y\n1,2\n");
}

TEST_F(BadInput, ASaveIntoAFolderThatVanishedFailsWithOneLine) {
  write("gone/old.csv", "x,y\n1,2\n");
  fs::remove_all(path("gone"));
  const CliRun r =
      run({"plan", "--map", QString::fromStdString(kMap4), "--out", file("gone/old.csv")});
  expectRefused(r, {path("gone/old.csv"), "No such file or directory"}, "vanished");
  EXPECT_FALSE(fs::exists(path("gone")));
}

}  // namespace
}  // namespace bd
