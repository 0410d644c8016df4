// SPDX-License-Identifier: MIT
#include "planner/map/ros_map_io.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "planner/core/input_error.h"
#include "planner/map/image_pixels.h"
#include "planner/map/yaml_fields.h"

namespace bd {

namespace {

namespace fs = std::filesystem;

double readThreshold(const YAML::Node& root, const std::string& file, const std::string& key,
                     double fallback) {
  const YAML::Node node = root[key];
  if (!node.IsDefined() || node.IsNull())
    return fallback;
  const double v = yamlio::readDouble(node, file, key);
  if (v < 0.0 || v > 1.0) {
    throw InputError(yamlio::where(file, node) + key + ": " + node.Scalar() + " is outside [0, 1]");
  }
  return v;
}

RosMapMode parseMode(const YAML::Node& node, const std::string& file) {
  if (!node.IsDefined() || node.IsNull())
    return RosMapMode::Trinary;
  std::string text = yamlio::readString(node, file, "mode");
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (text == "trinary")
    return RosMapMode::Trinary;
  if (text == "scale")
    return RosMapMode::Scale;
  if (text == "raw")
    return RosMapMode::Raw;
  throw InputError(yamlio::where(file, node) + "mode: unknown mode '" + node.Scalar() +
                   "' (expected trinary, scale or raw)");
}

unsigned char pgmValue(CellState s) {
  switch (s) {
    case CellState::Free:
      return 254;
    case CellState::Occupied:
      return 0;
    case CellState::Unknown:
      return 205;
  }
  return 205;
}

}  // namespace

RosMapMetadata readRosMapMetadata(const std::string& yamlPath) {
  const YAML::Node root = yamlio::loadMappingFile(yamlPath);
  RosMapMetadata meta;
  const YAML::Node image = root["image"];
  meta.image = yamlio::readString(image, yamlPath, "image");
  if (meta.image.empty()) {
    throw InputError(yamlio::where(yamlPath, image) + "image: empty file name");
  }
  if (!fs::path(meta.image).is_absolute()) {
    meta.image = (fs::path(yamlPath).parent_path() / meta.image).string();
  }
  const YAML::Node resolution = root["resolution"];
  meta.resolution = yamlio::readDouble(resolution, yamlPath, "resolution");
  if (meta.resolution <= 0.0) {
    throw InputError(yamlio::where(yamlPath, resolution) + "resolution: " + resolution.Scalar() +
                     " must be > 0 (metres per pixel)");
  }
  const std::vector<double> origin = yamlio::readNumbers(root["origin"], yamlPath, "origin", 3);
  meta.origin = MapOrigin{origin[0], origin[1], origin[2]};
  if (root["negate"].IsDefined() && !root["negate"].IsNull()) {
    meta.negate = yamlio::readBool(root["negate"], yamlPath, "negate");
  }
  meta.occupiedThresh = readThreshold(root, yamlPath, "occupied_thresh", 0.65);
  meta.freeThresh = readThreshold(root, yamlPath, "free_thresh", 0.196);
  if (meta.freeThresh > meta.occupiedThresh) {
    throw InputError(yamlio::where(yamlPath, root["free_thresh"]) + "free_thresh " +
                     yamlio::exact(meta.freeThresh) + " is above occupied_thresh " +
                     yamlio::exact(meta.occupiedThresh));
  }
  meta.mode = parseMode(root["mode"], yamlPath);
  meta.start = yamlio::readOptionalPoint(root, yamlPath, "start");
  meta.goal = yamlio::readOptionalPoint(root, yamlPath, "goal");
  meta.datum = yamlio::readOptionalDatum(root, yamlPath, "datum");
  if (root["robot"].IsDefined() && !root["robot"].IsNull())
    meta.robot = yamlio::readString(root["robot"], yamlPath, "robot");
  return meta;
}

int rosOccupancyValue(double grey, double alpha, bool hasAlpha, const RosMapMetadata& meta) {
  const bool alphaInShade = meta.mode == RosMapMode::Trinary && hasAlpha;
  const double shade = alphaInShade ? (3.0 * grey + alpha) / 4.0 : grey;
  const double occ = meta.negate ? shade : 1.0 - shade;
  switch (meta.mode) {
    case RosMapMode::Trinary:
      if (occ > meta.occupiedThresh)
        return 100;
      if (occ < meta.freeThresh)
        return 0;
      return -1;
    case RosMapMode::Scale: {
      if (alpha < 1.0)
        return -1;
      if (occ > meta.occupiedThresh)
        return 100;
      if (occ < meta.freeThresh)
        return 0;
      const double span = meta.occupiedThresh - meta.freeThresh;
      if (span <= 0.0)
        return 100;  // occ == both thresholds
      return static_cast<int>(std::rint((occ - meta.freeThresh) / span * 100.0));
    }
    case RosMapMode::Raw: {
      const double v = std::round(shade * 255.0);
      return v >= 0.0 && v <= 100.0 ? static_cast<int>(v) : -1;
    }
  }
  return -1;
}

CellState cellFromRosValue(int value, const MapLoadOptions& options) {
  if (value < 0)
    return options.unknownIsFree ? CellState::Free : CellState::Unknown;
  return value >= options.occupiedAtOrAbove ? CellState::Occupied : CellState::Free;
}

LoadedMap loadRosMap(const std::string& yamlPath, const MapLoadOptions& options) {
  if (options.occupiedAtOrAbove < 1 || options.occupiedAtOrAbove > 100) {
    throw InputError("occupiedAtOrAbove must be 1..100");
  }
  const RosMapMetadata meta = readRosMapMetadata(yamlPath);
  const imageio::ImagePixels image = [&] {
    try {
      return imageio::readImagePixels(meta.image);
    } catch (const InputError& e) {
      throw InputError(yamlPath + ": image: " + e.what());
    }
  }();
  LoadedMap loaded;
  loaded.grid = OccupancyGrid(image.width(), image.height(), meta.resolution, meta.origin);
  loaded.grid.setDatum(meta.datum);
  const bool hasAlpha = image.hasAlpha();
  for (int r = 0; r < image.height(); ++r) {
    for (int c = 0; c < image.width(); ++c) {
      const int value = rosOccupancyValue(image.grey(c, r), image.alpha(c, r), hasAlpha, meta);
      loaded.grid.setState(c, r, cellFromRosValue(value, options));
    }
  }
  if (meta.start) {
    checkInsideMap(loaded.grid, *meta.start, yamlPath, "start");
  }
  if (meta.goal) {
    checkInsideMap(loaded.grid, *meta.goal, yamlPath, "goal");
  }
  loaded.start = meta.start;
  loaded.goal = meta.goal;
  loaded.robot = meta.robot;
  loaded.path = yamlPath;
  loaded.mapPath = yamlPath;
  loaded.format = MapFormat::RosYaml;
  return loaded;
}

std::vector<PendingFile> rosMapFiles(const OccupancyGrid& grid, const std::string& yamlPath,
                                     std::optional<Point2> start, std::optional<Point2> goal) {
  if (grid.width() <= 0 || grid.height() <= 0) {
    throw InputError(yamlPath + ": cannot save an empty map");
  }
  const fs::path imagePath = fs::path(yamlPath).replace_extension(".pgm");
  std::vector<unsigned char> pixels(static_cast<std::size_t>(grid.width()) * grid.height());
  for (int r = 0; r < grid.height(); ++r) {
    for (int c = 0; c < grid.width(); ++c) {
      pixels[static_cast<std::size_t>(r) * grid.width() + c] = pgmValue(grid.state(c, r));
    }
  }
  std::string yaml;
  yaml += "image: " + imagePath.filename().string() + "\n";
  yaml += "mode: trinary\n";
  yaml += "resolution: " + yamlio::exact(grid.resolution()) + "\n";
  const MapOrigin& origin = grid.origin();
  yaml += "origin: " + yamlio::numbersText({origin.x, origin.y, origin.yaw}) + "\n";
  yaml += "negate: 0\n";
  yaml += "occupied_thresh: 0.65\n";
  yaml += "free_thresh: 0.196\n";
  if (start || goal) {
    yaml += "# Bulldozer Studio: default start and goal, pixel units (x right, y down, top-left)\n";
  }
  if (start)
    yaml += "start: " + yamlio::pointText(*start) + "\n";
  if (goal)
    yaml += "goal: " + yamlio::pointText(*goal) + "\n";
  if (grid.datum()) {
    yaml +=
        "# Bulldozer Studio: WGS-84 latitude, longitude of world (0, 0) and the compass heading\n"
        "# of world +y, degrees\n";
    yaml += "datum: " + yamlio::datumText(*grid.datum()) + "\n";
  }
  return {PendingFile{imagePath.string(), imageio::encodePgm(grid.width(), grid.height(), pixels)},
          PendingFile{yamlPath, yaml}};
}

void saveRosMap(const OccupancyGrid& grid, const std::string& yamlPath, std::optional<Point2> start,
                std::optional<Point2> goal) {
  writeFilesAtomically(rosMapFiles(grid, yamlPath, start, goal));
}

}  // namespace bd
