// SPDX-License-Identifier: MIT
// Bad input the readers must refuse with one clear message (README, "Bad input"), the defined
// reading of 16-bit and alpha PNGs, the map size limit checked from the header before any pixel
// is allocated, and saves that fail (full disk, read-only folder, vanished folder) leaving the old
// file byte for byte.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "planner/map/atomic_file.h"
#include "planner/map/map_io.h"
#include "planner/map/map_limits.h"
#include "planner/map/ros_map_io.h"
#include "test_files.h"
#include "tests/support/unprivileged.h"

namespace bd {
namespace {

using testing::inputErrorOf;
using testing::TempDir;
using testing::writeText;

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::string be32(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
          static_cast<char>(v)};
}

// The first 33 bytes of a PNG whose header claims `width` x `height` (8-bit grey), and no pixels.
std::string pngHeaderOnly(std::uint32_t width, std::uint32_t height) {
  std::string b("\x89PNG\r\n\x1a\n", 8);
  b += be32(13) + "IHDR" + be32(width) + be32(height);
  b += std::string("\x08\x00\x00\x00\x00", 5);
  b += be32(0);  // CRC (not checked before the size)
  return b;
}

std::string bmpHeaderOnly(std::int32_t width, std::int32_t height) {
  std::string b = "BM";
  b.resize(54, '\0');
  auto le = [&](std::size_t at, std::int32_t v) {
    for (int k = 0; k < 4; ++k)
      b[at + k] = static_cast<char>((static_cast<std::uint32_t>(v) >> (8 * k)) & 0xFF);
  };
  le(10, 54);
  le(14, 40);
  le(18, width);
  le(22, height);
  b[26] = 1;
  b[28] = 24;
  return b;
}

// SOI, then a baseline start-of-frame claiming the size, then nothing.
std::string jpegHeaderOnly(std::uint16_t width, std::uint16_t height) {
  std::string b("\xFF\xD8\xFF\xC0\x00\x0B\x08", 7);
  b += static_cast<char>(height >> 8);
  b += static_cast<char>(height & 0xFF);
  b += static_cast<char>(width >> 8);
  b += static_cast<char>(width & 0xFF);
  b += std::string("\x01\x01\x11\x00", 4);
  return b;
}

void writePgmFile(const TempDir& dir) {
  testing::writePgm(dir.file("m.pgm"), 3, 2, {254, 254, 254, 0, 254, 254});
}

TEST(MapLimits, TheLimitIsWhatTheHeaderSays) {
  EXPECT_NO_THROW(checkMapSize(8000, 8000, "x"));
  EXPECT_NO_THROW(checkMapSize(kMaxMapSide, kMaxMapPixels / kMaxMapSide, "x"));
  EXPECT_TRUE(has(inputErrorOf([] { checkMapSize(8001, 8000, "f.png"); }), "larger than the"));
  EXPECT_TRUE(has(inputErrorOf([] { checkMapSize(kMaxMapSide + 1, 1, "f.png"); }), "f.png: a"));
  EXPECT_TRUE(has(inputErrorOf([] { checkMapSize(0, 0, "f.png"); }), "0x0 pixels (empty)"));
  EXPECT_TRUE(has(inputErrorOf([] { checkMapSize(100000, 100000, "f"); }), "100000x100000"));
}

// Each header claims 100000 x 100000 (10^10 pixels, 10 GB at one byte a pixel) in a file of a few
// dozen bytes: the message names the limit, so the header check refused it (a decoder that tried
// would have failed on the missing pixels with "not a readable image" instead, or run out of
// memory).
TEST(MapLimits, EveryReaderRefusesAHugeHeaderBeforeAllocating) {
  TempDir dir;
  writeText(dir.file("huge.png"), pngHeaderOnly(100000, 100000));
  writeText(dir.file("huge.pgm"), "P5\n100000 100000\n255\n");
  writeText(dir.file("huge_ascii.pgm"), "P2\n100000 100000\n255\n0 0 0\n");
  writeText(dir.file("huge.ppm"), "P6\n100000 100000\n255\n");
  writeText(dir.file("huge.bmp"), bmpHeaderOnly(100000, -100000));
  writeText(dir.file("huge.jpg"), jpegHeaderOnly(60000, 60000));
  writeText(dir.file("huge.map"), "type octile\nheight 100000\nwidth 100000\nmap\n");
  writeText(dir.file("wide.map"), "type octile\nheight 9000\nwidth 9000\nmap\n");
  writeText(dir.file("ros.yaml"), "image: huge.png\nresolution: 0.05\norigin: [0, 0, 0]\n");
  for (const char* name : {"huge.png", "huge.pgm", "huge_ascii.pgm", "huge.ppm", "huge.bmp",
                           "huge.jpg", "huge.map", "wide.map", "ros.yaml"}) {
    const std::string e = inputErrorOf([&] { loadMap(dir.file(name)); });
    EXPECT_TRUE(has(e, "larger than the")) << name << ": " << e;
    EXPECT_TRUE(has(e, name)) << e;
  }
}

TEST(BadInput, EmptyTruncatedAndZeroSizedImages) {
  TempDir dir;
  writeText(dir.file("empty.png"), "");
  writeText(dir.file("empty.yaml"), "");
  writeText(dir.file("empty.map"), "");
  writeText(dir.file("zero.pgm"), "P5\n0 0\n255\n");
  writeText(dir.file("zero.png"), pngHeaderOnly(0, 0));
  writeText(dir.file("zero.map"), "type octile\nheight 0\nwidth 0\nmap\n");
  cv::Mat ok(20, 30, CV_8UC1, cv::Scalar(255));
  std::vector<unsigned char> png;
  cv::imencode(".png", ok, png);
  writeText(dir.file("cut.png"), std::string(png.begin(), png.begin() + png.size() / 2));
  writeText(dir.file("cut.pgm"), "P5\n30 20\n255\n" + std::string(100, '\xff'));
  std::string damaged(png.begin(), png.end());
  damaged[damaged.size() - 17] ^= 0x5A;  // the last byte of IDAT data (then its CRC, then IEND)
  writeText(dir.file("crc.png"), damaged);
  const std::pair<const char*, const char*> cases[] = {
      {"crc.png", "not a readable PNG image (corrupt: the CRC of its IDAT chunk does not match)"},
      {"empty.png", "image file is empty"},
      {"empty.yaml", "found an empty file"},
      {"empty.map", "no 'map' line"},
      {"zero.pgm", "0x0 pixels (empty)"},
      {"zero.png", "0x0 pixels (empty)"},
      {"zero.map", "height: '0' is not a positive whole number"},
      {"cut.png", "not a readable PNG image (truncated: the file ends inside its"},
      {"cut.pgm", "truncated: expected 600 bytes"},
  };
  for (const auto& [name, message] : cases) {
    const std::string e = inputErrorOf([&] { loadMap(dir.file(name)); });
    EXPECT_TRUE(has(e, message)) << name << ": " << e;
    EXPECT_TRUE(has(e, name)) << e;
  }
}

TEST(BadInput, YamlWithDuplicateKeysOrWrongTypes) {
  TempDir dir;
  writePgmFile(dir);
  writeText(dir.file("twice.yaml"),
            "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nresolution: 0.5\n");
  writeText(dir.file("twice_param.yaml"), "map: m.yaml\nparameters:\n  block: 10\n  block: 20\n");
  writeText(dir.file("m.yaml"), "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n");
  writeText(dir.file("list.yaml"), "image: m.pgm\nresolution: [1, 2]\norigin: [0, 0, 0]\n");
  writeText(dir.file("text.yaml"), "image: m.pgm\nresolution: fine\norigin: [0, 0, 0]\n");
  writeText(dir.file("origin.yaml"), "image: m.pgm\nresolution: 0.05\norigin: 3\n");
  writeText(dir.file("start.yaml"), "map: m.yaml\nstart: {x: 1, y: 2}\n");
  const std::pair<const char*, const char*> cases[] = {
      {"twice.yaml", "line 4: duplicate key 'resolution' (first on line 2)"},
      {"twice_param.yaml", "line 4: duplicate key 'block' (first on line 3)"},
      {"list.yaml", "resolution: expected a number, found a list"},
      {"text.yaml", "resolution: 'fine' is not a number"},
      {"origin.yaml", "origin: expected a list of 3 numbers, found '3'"},
      {"start.yaml", "start: expected a list of 2 numbers, found a mapping"},
  };
  for (const auto& [name, message] : cases) {
    const std::string e = inputErrorOf([&] { loadMap(dir.file(name)); });
    EXPECT_TRUE(has(e, message)) << name << ": " << e;
    EXPECT_TRUE(has(e, name)) << e;
  }
}

// 16-bit and alpha PNGs are maps, read as README "Map formats" says: grey = mean of R, G, B scaled
// to 0..255, below 128 occupied; a pixel less than half opaque is free.
TEST(BadInput, SixteenBitAndAlphaPngsHaveADefinedReading) {
  TempDir dir;
  cv::Mat grey16(1, 4, CV_16UC1);
  grey16.at<std::uint16_t>(0, 0) = 0;
  grey16.at<std::uint16_t>(0, 1) = 32767;  // 127.498 of 255: occupied
  grey16.at<std::uint16_t>(0, 2) = 32896;  // 128.0 of 255: free
  grey16.at<std::uint16_t>(0, 3) = 65535;
  ASSERT_TRUE(cv::imwrite(dir.file("g16.png"), grey16));
  const LoadedMap g = loadMap(dir.file("g16.png"));
  ASSERT_EQ(g.grid.width(), 4);
  EXPECT_EQ(g.grid.state(0, 0), CellState::Occupied);
  EXPECT_EQ(g.grid.state(1, 0), CellState::Occupied);
  EXPECT_EQ(g.grid.state(2, 0), CellState::Free);
  EXPECT_EQ(g.grid.state(3, 0), CellState::Free);

  cv::Mat rgba(1, 4, CV_8UC4);                    // OpenCV order B, G, R, A
  rgba.at<cv::Vec4b>(0, 0) = {0, 0, 0, 255};      // black, opaque: occupied
  rgba.at<cv::Vec4b>(0, 1) = {0, 0, 0, 127};      // black, under half opaque: free
  rgba.at<cv::Vec4b>(0, 2) = {0, 0, 0, 128};      // black, half opaque: occupied
  rgba.at<cv::Vec4b>(0, 3) = {255, 255, 255, 0};  // white, transparent: free
  ASSERT_TRUE(cv::imwrite(dir.file("a.png"), rgba));
  const LoadedMap a = loadMap(dir.file("a.png"));
  EXPECT_EQ(a.grid.state(0, 0), CellState::Occupied);
  EXPECT_EQ(a.grid.state(1, 0), CellState::Free);
  EXPECT_EQ(a.grid.state(2, 0), CellState::Occupied);
  EXPECT_EQ(a.grid.state(3, 0), CellState::Free);

  cv::Mat rgba16(1, 2, CV_16UC4);
  rgba16.at<cv::Vec<std::uint16_t, 4>>(0, 0) = {0, 0, 0, 65535};
  rgba16.at<cv::Vec<std::uint16_t, 4>>(0, 1) = {0, 0, 0, 1000};
  ASSERT_TRUE(cv::imwrite(dir.file("a16.png"), rgba16));
  const LoadedMap a16 = loadMap(dir.file("a16.png"));
  EXPECT_EQ(a16.grid.state(0, 0), CellState::Occupied);
  EXPECT_EQ(a16.grid.state(1, 0), CellState::Free);
}

// ---- saves that fail leave the old file byte for byte --------------------------------------

std::vector<std::string> sorted(std::vector<std::string> v) {
  std::sort(v.begin(), v.end());
  return v;
}

TEST(FailedSave, AFullDiskReportsNoSpaceAndKeepsTheOldFiles) {
  TempDir dir;
  OccupancyGrid grid(6, 4);
  saveRosMap(grid, dir.file("m.yaml"));
  const std::string yaml = testing::readText(dir.file("m.yaml"));
  const std::string pgm = testing::readText(dir.file("m.pgm"));
  grid.setState(1, 1, CellState::Occupied);
  setFullDiskForTesting(true);
  const std::string e = inputErrorOf([&] { saveRosMap(grid, dir.file("m.yaml")); });
  const std::string single = inputErrorOf([&] { writeFileAtomically(dir.file("m.yaml"), "x"); });
  setFullDiskForTesting(false);
  EXPECT_TRUE(has(e, "No space left on device")) << e;
  EXPECT_TRUE(has(e, dir.file("m.pgm"))) << e;
  EXPECT_TRUE(has(single, "No space left on device")) << single;
  EXPECT_EQ(testing::readText(dir.file("m.yaml")), yaml);
  EXPECT_EQ(testing::readText(dir.file("m.pgm")), pgm);
  EXPECT_EQ(sorted(dir.entries()), (std::vector<std::string>{"m.pgm", "m.yaml"}));
  saveRosMap(grid, dir.file("m.yaml"));  // and with the fault off it saves again
  EXPECT_EQ(loadMap(dir.file("m.yaml")).grid.state(1, 1), CellState::Occupied);
}

TEST(FailedSave, AReadOnlyFolderReportsPermissionDeniedAndKeepsTheOldFile) {
  TempDir dir;
  writeFileAtomically(dir.file("a.txt"), "old");
  ASSERT_EQ(::chmod(dir.path().c_str(), 0555), 0);
  std::string e;
  {
    test::Unprivileged nobody;  // root ignores the mode
    if (!nobody.ok())
      GTEST_SKIP() << "running as root and cannot drop to nobody";
    e = inputErrorOf([&] { writeFileAtomically(dir.file("a.txt"), "new"); });
  }
  ::chmod(dir.path().c_str(), 0755);
  EXPECT_TRUE(has(e, "Permission denied")) << e;
  EXPECT_TRUE(has(e, dir.file("a.txt"))) << e;
  EXPECT_EQ(testing::readText(dir.file("a.txt")), "old");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"a.txt"});
}

TEST(FailedSave, AVanishedFolderIsReportedAndNothingIsCreated) {
  TempDir dir;
  std::filesystem::create_directory(dir.file("gone"));
  writeFileAtomically(dir.file("gone/a.txt"), "old");
  std::filesystem::remove_all(dir.file("gone"));
  const std::string e = inputErrorOf([&] { writeFileAtomically(dir.file("gone/a.txt"), "new"); });
  EXPECT_TRUE(has(e, "No such file or directory")) << e;
  EXPECT_TRUE(has(e, "gone/a.txt")) << e;
  EXPECT_FALSE(std::filesystem::exists(dir.file("gone")));
}

}  // namespace
}  // namespace bd
