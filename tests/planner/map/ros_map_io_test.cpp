// SPDX-License-Identifier: MIT
#include "planner/map/ros_map_io.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>

#include "planner/map/map_io.h"
#include "test_files.h"

namespace bd {
namespace {

using testing::inputErrorOf;
using testing::TempDir;
using testing::writePgm;
using testing::writeText;

// A 1-row PGM with the given grey values and a YAML with `extra` appended.
LoadedMap loadRow(const TempDir& dir, const std::vector<unsigned char>& values,
                  const std::string& extra, const MapLoadOptions& options = {}) {
  writePgm(dir.file("row.pgm"), static_cast<int>(values.size()), 1, values);
  writeText(dir.file("row.yaml"),
            "image: row.pgm\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\n" + extra);
  return loadMap(dir.file("row.yaml"), options);
}

std::vector<CellState> rowStates(const LoadedMap& m) {
  std::vector<CellState> s;
  for (int c = 0; c < m.grid.width(); ++c)
    s.push_back(m.grid.state(c, 0));
  return s;
}

constexpr CellState F = CellState::Free, O = CellState::Occupied, U = CellState::Unknown;

TEST(RosMapIo, TrinaryThresholdsAreStrictAsInMapServer) {
  TempDir dir;
  // occ = 1 - v/255: 89 -> 0.651 (> 0.65 occupied), 90 -> 0.647 (unknown),
  // 205 -> 0.19608 (not < 0.196: unknown), 206 -> 0.192 (free).
  const LoadedMap m = loadRow(dir, {0, 89, 90, 205, 206, 254, 255},
                              "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  EXPECT_EQ(rowStates(m), (std::vector<CellState>{O, O, U, U, F, F, F}));
  EXPECT_EQ(m.format, MapFormat::RosYaml);
}

TEST(RosMapIo, NegateSwapsBlackAndWhite) {
  TempDir dir;
  // negate: occ = v/255: 166 -> 0.651 occupied, 165 -> 0.647 unknown, 50 -> 0.196 unknown, 49 free.
  const LoadedMap m = loadRow(dir, {0, 49, 50, 165, 166, 255}, "negate: 1\n");
  EXPECT_EQ(rowStates(m), (std::vector<CellState>{F, F, U, U, O, O}));
}

TEST(RosMapIo, ScaleModeGivesLinearValuesBetweenThresholds) {
  RosMapMetadata meta;
  meta.mode = RosMapMode::Scale;
  meta.freeThresh = 0.25;
  meta.occupiedThresh = 0.75;
  auto value = [&](int v) { return rosOccupancyValue(v / 255.0, 1.0, false, meta); };
  EXPECT_EQ(value(0), 100);
  EXPECT_EQ(value(255), 0);
  EXPECT_EQ(value(127), 50);  // occ 0.50196 -> rint(50.39)
  EXPECT_EQ(value(130), 48);  // occ 0.49020 -> rint(48.04)
  EXPECT_EQ(value(60), 100);  // occ 0.765 > 0.75
  // A pixel that is not fully opaque is unknown in scale mode, whatever its shade.
  EXPECT_EQ(rosOccupancyValue(1.0, 254.0 / 255.0, true, meta), -1);
  meta.negate = true;
  EXPECT_EQ(value(0), 0);
  EXPECT_EQ(value(255), 100);
}

TEST(RosMapIo, ScaleModeIntermediateValuesUseTheLethalThreshold) {
  TempDir dir;
  const std::string yaml = "mode: scale\nfree_thresh: 0.25\noccupied_thresh: 0.75\n";
  // values 127 -> 50, 130 -> 48
  EXPECT_EQ(rowStates(loadRow(dir, {0, 127, 130, 255}, yaml)),
            (std::vector<CellState>{O, F, F, F}));
  MapLoadOptions strict;
  strict.occupiedAtOrAbove = 50;
  EXPECT_EQ(rowStates(loadRow(dir, {0, 127, 130, 255}, yaml, strict)),
            (std::vector<CellState>{O, O, F, F}));
}

TEST(RosMapIo, ScaleModeTransparentPixelsAreUnknown) {
  TempDir dir;
  cv::Mat bgra(1, 3, CV_8UC4);
  bgra.at<cv::Vec4b>(0, 0) = {255, 255, 255, 255};
  bgra.at<cv::Vec4b>(0, 1) = {255, 255, 255, 0};
  bgra.at<cv::Vec4b>(0, 2) = {0, 0, 0, 255};
  ASSERT_TRUE(cv::imwrite(dir.file("a.png"), bgra));
  writeText(dir.file("a.yaml"), "image: a.png\nresolution: 1\norigin: [0, 0, 0]\nmode: scale\n");
  const LoadedMap m = loadMap(dir.file("a.yaml"));
  EXPECT_EQ(rowStates(m), (std::vector<CellState>{F, U, O}));
}

TEST(RosMapIo, TrinaryModeAveragesAlphaIntoTheShadeAsNav2Does) {
  TempDir dir;
  cv::Mat bgra(1, 2, CV_8UC4);
  bgra.at<cv::Vec4b>(0, 0) = {255, 255, 255, 255};  // shade 1 -> free
  bgra.at<cv::Vec4b>(0, 1) = {255, 255, 255, 0};    // shade 0.75 -> occ 0.25 -> unknown
  ASSERT_TRUE(cv::imwrite(dir.file("a.png"), bgra));
  writeText(dir.file("a.yaml"), "image: a.png\nresolution: 1\norigin: [0, 0, 0]\n");
  EXPECT_EQ(rowStates(loadMap(dir.file("a.yaml"))), (std::vector<CellState>{F, U}));
}

TEST(RosMapIo, RawModeTakesPixelValuesAsOccupancy) {
  TempDir dir;
  const std::vector<unsigned char> values{0, 50, 99, 100, 101, 255};
  EXPECT_EQ(rowStates(loadRow(dir, values, "mode: raw\n")),
            (std::vector<CellState>{F, F, F, O, U, U}));
  MapLoadOptions half;
  half.occupiedAtOrAbove = 50;
  EXPECT_EQ(rowStates(loadRow(dir, values, "mode: Raw\nnegate: 1\n", half)),
            (std::vector<CellState>{F, O, O, O, U, U}))
      << "raw ignores negate; mode names are case-insensitive";
}

TEST(RosMapIo, UnknownIsFreeOption) {
  TempDir dir;
  MapLoadOptions options;
  options.unknownIsFree = true;
  EXPECT_EQ(rowStates(loadRow(dir, {0, 205, 255}, "", options)), (std::vector<CellState>{O, F, F}));
}

TEST(RosMapIo, ImageIsRelativeToTheYamlAndRowsStayTopDown) {
  TempDir dir;
  std::filesystem::create_directories(dir.path() / "sub" / "img");
  // 2x2: top-left black, bottom-right black.
  writePgm(dir.file("sub/img/m.pgm"), 2, 2, {0, 255, 255, 0});
  writeText(dir.file("sub/m.yaml"),
            "image: img/m.pgm\nresolution: 0.1\norigin: [-1.5, 2.0, 0.25]\n"
            "start: [0.5, 1.5]\ngoal: [1.25, 0.75]\nunknown_extra_key: 3\n");
  const LoadedMap m = loadMap(dir.file("sub/m.yaml"));
  EXPECT_EQ(m.grid.state(0, 0), O);
  EXPECT_EQ(m.grid.state(1, 0), F);
  EXPECT_EQ(m.grid.state(1, 1), O);
  EXPECT_DOUBLE_EQ(m.grid.resolution(), 0.1);
  EXPECT_EQ(m.grid.origin(), (MapOrigin{-1.5, 2.0, 0.25}));
  ASSERT_TRUE(m.start && m.goal);
  EXPECT_EQ(*m.start, (Point2{0.5, 1.5}));
  EXPECT_EQ(*m.goal, (Point2{1.25, 0.75}));
}

TEST(RosMapIo, SaveThenLoadGivesTheSameGridStartAndGoal) {
  TempDir dir;
  std::mt19937 rng(7);
  OccupancyGrid grid(37, 23, 0.1, MapOrigin{1.25, -2.5, 0.3});
  for (auto& c : grid.cells().data())
    c = static_cast<CellState>(rng() % 3);
  const Point2 start{3.25, 4.5}, goal{30.125, 20.75};
  saveRosMap(grid, dir.file("saved.yaml"), start, goal);
  const LoadedMap m = loadMap(dir.file("saved.yaml"));
  EXPECT_EQ(m.grid, grid);
  EXPECT_EQ(m.start, start);
  EXPECT_EQ(m.goal, goal);
  // Without start/goal the keys are absent.
  saveRosMap(grid, dir.file("plain.yaml"));
  const LoadedMap p = loadMap(dir.file("plain.yaml"));
  EXPECT_EQ(p.grid, grid);
  EXPECT_FALSE(p.start.has_value());
  EXPECT_FALSE(p.goal.has_value());
  // No temporary file is left behind.
  EXPECT_EQ(dir.entries().size(), 4u);
}

TEST(RosMapIo, SaveThenLoadKeepsTheDatumExactly) {
  TempDir dir;
  OccupancyGrid grid(5, 4, 0.1, MapOrigin{1.25, -2.5, 0.3});
  grid.setState(1, 2, O);
  for (const GeoDatum datum :
       {GeoDatum{48.137154123456789, 11.576124987654321, 37.25},
        GeoDatum{-33.9, 0.1 + 0.2, 359.99999999999994}, GeoDatum{-89.89, -180.0, 0.0}}) {
    grid.setDatum(datum);
    saveRosMap(grid, dir.file("geo.yaml"));
    const LoadedMap m = loadMap(dir.file("geo.yaml"));
    ASSERT_TRUE(m.grid.datum().has_value());
    EXPECT_EQ(*m.grid.datum(), datum);
    EXPECT_EQ(m.grid, grid);
  }
}

TEST(RosMapIo, TheDatumIsWrittenAsOriginIs) {
  TempDir dir;
  OccupancyGrid grid(2, 2);
  grid.setDatum(GeoDatum{48.1, 11.5, 90.0});
  saveRosMap(grid, dir.file("geo.yaml"));
  const std::string yaml = testing::readText(dir.file("geo.yaml"));
  EXPECT_NE(yaml.find("\norigin: [0, 0, 0]\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("\ndatum: [48.1, 11.5, 90]\n"), std::string::npos) << yaml;
}

TEST(RosMapIo, AMapWithoutTheDatumKeyHasNone) {
  TempDir dir;
  EXPECT_FALSE(loadRow(dir, {0, 255}, "").grid.datum().has_value());
  EXPECT_FALSE(loadRow(dir, {0, 255}, "datum:\n").grid.datum().has_value()) << "null: absent";
  saveRosMap(OccupancyGrid(2, 2), dir.file("plain.yaml"));
  EXPECT_EQ(testing::readText(dir.file("plain.yaml")).find("datum"), std::string::npos);
  EXPECT_EQ(loadRow(dir, {0, 255}, "datum: [48.1, 11.5, -90]\n").grid.datum(),
            (GeoDatum{48.1, 11.5, 270.0}))
      << "the heading is wrapped into [0, 360)";
}

TEST(RosMapIo, ABadDatumIsOneLineNamingTheFileAndTheKey) {
  TempDir dir;
  const auto errorFor = [&](const std::string& datum) {
    return inputErrorOf([&] { loadRow(dir, {0, 255}, "datum: " + datum + "\n"); });
  };
  const std::string at = dir.file("row.yaml") + ": line 4: ";
  EXPECT_EQ(
      errorFor("[91, 11.5, 0]"),
      at + "datum: latitude 91 is outside (-89.9, 89.9) degrees (the poles are not supported)");
  EXPECT_EQ(errorFor("[48.1, 181, 0]"), at + "datum: longitude 181 is outside [-180, 180] degrees");
  EXPECT_EQ(errorFor("[48.1, 11.5]"),
            at + "datum: expected a list of 3 numbers, found a list of 2");
  EXPECT_EQ(errorFor("here"), at + "datum: expected a list of 3 numbers, found 'here'");
  EXPECT_EQ(errorFor("[48.1, east, 0]"), at + "datum[1]: 'east' is not a number");
  EXPECT_EQ(errorFor("[.nan, 11.5, 0]"), at + "datum[0]: '.nan' is not a number");
}

TEST(RosMapIo, SavedFileIsWhatMapServerExpects) {
  TempDir dir;
  OccupancyGrid grid(3, 1);
  grid.setState(0, 0, O);
  grid.setState(2, 0, U);
  saveRosMap(grid, dir.file("x.yaml"));
  const std::string yaml = testing::readText(dir.file("x.yaml"));
  EXPECT_NE(yaml.find("image: x.pgm\n"), std::string::npos);
  EXPECT_NE(yaml.find("mode: trinary\n"), std::string::npos);
  EXPECT_NE(yaml.find("negate: 0\n"), std::string::npos);
  EXPECT_NE(yaml.find("occupied_thresh: 0.65\n"), std::string::npos);
  EXPECT_NE(yaml.find("free_thresh: 0.196\n"), std::string::npos);
  const std::string pgm = testing::readText(dir.file("x.pgm"));
  EXPECT_EQ(pgm, std::string("P5\n3 1\n255\n") + char(0) + char(254) + char(205));
}

TEST(RosMapIo, FailedSaveLeavesThePreviousFilesIntact) {
  TempDir dir;
  OccupancyGrid grid(4, 4);
  saveRosMap(grid, dir.file("m.yaml"), Point2{1, 1});
  const std::string before = testing::readText(dir.file("m.yaml"));
  // The image's name is taken by a directory: the save must fail before touching m.yaml.
  std::filesystem::remove(dir.file("m.pgm"));
  std::filesystem::create_directory(dir.file("m.pgm"));
  grid.setState(0, 0, O);
  const std::string error = inputErrorOf([&] { saveRosMap(grid, dir.file("m.yaml")); });
  EXPECT_NE(error.find("m.pgm"), std::string::npos) << error;
  EXPECT_EQ(testing::readText(dir.file("m.yaml")), before);
  EXPECT_EQ(dir.entries().size(), 2u) << "no temporary file remains";
  // A directory that does not exist.
  const std::string missing = inputErrorOf([&] { saveRosMap(grid, dir.file("no/such/m.yaml")); });
  EXPECT_NE(missing.find("no/such/m"), std::string::npos) << missing;
}

struct BadYamlCase {
  const char* name;
  std::string yaml;
  std::vector<std::string> mustMention;
};

class RosMapIoErrors : public ::testing::TestWithParam<BadYamlCase> {};

TEST_P(RosMapIoErrors, NamesTheFileAndWhatIsWrong) {
  TempDir dir;
  writePgm(dir.file("ok.pgm"), 2, 2, {0, 255, 255, 0});
  writeText(dir.file("bad.yaml"), GetParam().yaml);
  const std::string error = inputErrorOf([&] { loadMap(dir.file("bad.yaml")); });
  EXPECT_EQ(error.rfind(dir.file("bad.yaml"), 0), 0u) << error;
  for (const auto& word : GetParam().mustMention) {
    EXPECT_NE(error.find(word), std::string::npos) << "'" << word << "' not in: " << error;
  }
}

const std::string kOk = "resolution: 0.05\norigin: [0, 0, 0]\n";

INSTANTIATE_TEST_SUITE_P(
    Cases, RosMapIoErrors,
    ::testing::Values(
        BadYamlCase{"MissingImageKey", "resolution: 0.05\norigin: [0, 0, 0]\n", {"image"}},
        BadYamlCase{
            "MissingImageFile", "image: nothere.pgm\n" + kOk, {"nothere.pgm", "does not exist"}},
        BadYamlCase{"ZeroResolution",
                    "image: ok.pgm\nresolution: 0\norigin: [0, 0, 0]\n",
                    {"line 2", "resolution", "> 0"}},
        BadYamlCase{"NegativeResolution",
                    "image: ok.pgm\nresolution: -0.1\norigin: [0,0,0]\n",
                    {"resolution"}},
        BadYamlCase{"TextResolution",
                    "image: ok.pgm\nresolution: fine\norigin: [0, 0, 0]\n",
                    {"line 2", "resolution", "'fine' is not a number"}},
        BadYamlCase{"MissingResolution", "image: ok.pgm\norigin: [0, 0, 0]\n", {"resolution"}},
        BadYamlCase{"OriginArity",
                    "image: ok.pgm\nresolution: 0.05\norigin: [0, 0]\n",
                    {"line 3", "origin", "3 numbers", "list of 2"}},
        BadYamlCase{"OriginText",
                    "image: ok.pgm\nresolution: 0.05\norigin: [0, zero, 0]\n",
                    {"origin[1]", "'zero'"}},
        BadYamlCase{"OccupiedAboveOne",
                    "image: ok.pgm\n" + kOk + "occupied_thresh: 1.5\n",
                    {"line 4", "occupied_thresh", "outside [0, 1]"}},
        BadYamlCase{"FreeBelowZero",
                    "image: ok.pgm\n" + kOk + "free_thresh: -0.1\n",
                    {"free_thresh", "outside [0, 1]"}},
        BadYamlCase{"FreeAboveOccupied",
                    "image: ok.pgm\n" + kOk + "occupied_thresh: 0.3\nfree_thresh: 0.5\n",
                    {"free_thresh", "above occupied_thresh"}},
        // Found by tests/fuzz/ros_map_fuzz: an occupied_thresh below the default free_thresh
        // (0.196, not in the file) threw YAML::InvalidNode from the message's line lookup.
        BadYamlCase{"OccupiedBelowTheDefaultFree",
                    "image: ok.pgm\n" + kOk + "occupied_thresh: 0.1\n",
                    {"free_thresh 0.196", "above occupied_thresh 0.1"}},
        BadYamlCase{"UnknownMode",
                    "image: ok.pgm\n" + kOk + "mode: ternary\n",
                    {"line 4", "mode", "ternary"}},
        BadYamlCase{"BadNegate", "image: ok.pgm\n" + kOk + "negate: maybe\n", {"negate", "maybe"}},
        BadYamlCase{"StartArity", "image: ok.pgm\n" + kOk + "start: [1]\n", {"start"}},
        BadYamlCase{"GoalOutside",
                    "image: ok.pgm\n" + kOk + "goal: [2.5, 0.5]\n",
                    {"goal", "outside the 2x2 map"}},
        BadYamlCase{"SyntaxError",
                    "image: ok.pgm\nresolution: [0.05\norigin: [0, 0, 0]\n",
                    {"line", "not valid YAML"}},
        BadYamlCase{"EmptyFile", "", {"empty"}},
        BadYamlCase{"NotAMapping", "- image\n- ok.pgm\n", {"mapping"}}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(RosMapIo, TruncatedOrCorruptImageIsAnError) {
  TempDir dir;
  writeText(dir.file("cut.pgm"), "P5\n10 10\n255\n" + std::string(57, '\xff'));
  writeText(dir.file("cut.yaml"), "image: cut.pgm\n" + kOk);
  std::string error = inputErrorOf([&] { loadMap(dir.file("cut.yaml")); });
  EXPECT_NE(error.find("cut.pgm"), std::string::npos) << error;
  EXPECT_NE(error.find("truncated"), std::string::npos) << error;
  EXPECT_NE(error.find("cut.yaml"), std::string::npos) << error;

  writeText(dir.file("junk.png"), "\x89PNG\r\n\x1a\n this is no png");
  writeText(dir.file("junk.yaml"), "image: junk.png\n" + kOk);
  error = inputErrorOf([&] { loadMap(dir.file("junk.yaml")); });
  EXPECT_NE(error.find("junk.png"), std::string::npos) << error;

  writeText(dir.file("hdr.pgm"), "P5\n10 ten\n255\n");
  writeText(dir.file("hdr.yaml"), "image: hdr.pgm\n" + kOk);
  error = inputErrorOf([&] { loadMap(dir.file("hdr.yaml")); });
  EXPECT_NE(error.find("height"), std::string::npos) << error;
}

TEST(RosMapIo, TruncatedPngIsAnError) {
  TempDir dir;
  cv::Mat img(64, 64, CV_8UC1);
  cv::randu(img, 0, 255);
  std::vector<unsigned char> png;
  ASSERT_TRUE(cv::imencode(".png", img, png));
  png.resize(png.size() / 2);
  writeText(dir.file("half.png"), std::string(png.begin(), png.end()));
  writeText(dir.file("half.yaml"), "image: half.png\n" + kOk);
  const std::string error = inputErrorOf([&] { loadMap(dir.file("half.yaml")); });
  EXPECT_NE(error.find("half.png"), std::string::npos) << error;
}

TEST(RosMapIo, UnreadableYamlIsAnError) {
  TempDir dir;
  const std::string error = inputErrorOf([&] { loadMap(dir.file("absent.yaml")); });
  EXPECT_NE(error.find("absent.yaml"), std::string::npos) << error;
  EXPECT_NE(error.find("does not exist"), std::string::npos) << error;
}

}  // namespace
}  // namespace bd

namespace bd {
namespace {

TEST(RosMapIo, PgmWithOtherMaximumValuesIsScaled) {
  testing::TempDir dir;
  // maxval 15: 15 is white (free), 0 black (occupied), 7 -> shade 0.467, occ 0.533 (unknown).
  testing::writeText(dir.file("m.pgm"),
                     std::string("P5\n# a comment\n3 1\n15\n") + char(15) + char(0) + char(7));
  // 16 bit, big-endian: 65535 white, 0 black.
  testing::writeText(dir.file("d.pgm"),
                     std::string("P5 2 1 65535\n") + char(255) + char(255) + char(0) + char(0));
  for (const char* name : {"m", "d"}) {
    testing::writeText(dir.file(std::string(name) + ".yaml"),
                       std::string("image: ") + name + ".pgm\nresolution: 1\norigin: [0, 0, 0]\n");
  }
  const LoadedMap m = loadMap(dir.file("m.yaml"));
  EXPECT_EQ(m.grid.state(0, 0), CellState::Free);
  EXPECT_EQ(m.grid.state(1, 0), CellState::Occupied);
  EXPECT_EQ(m.grid.state(2, 0), CellState::Unknown);
  const LoadedMap d = loadMap(dir.file("d.yaml"));
  EXPECT_EQ(d.grid.state(0, 0), CellState::Free);
  EXPECT_EQ(d.grid.state(1, 0), CellState::Occupied);
}

}  // namespace
}  // namespace bd
