// SPDX-License-Identifier: MIT
#include "planner/map/scenario_io.h"

#include <filesystem>

#include "planner/core/input_error.h"
#include "planner/map/ros_map_io.h"
#include "planner/map/yaml_fields.h"

namespace bd {

namespace {

namespace fs = std::filesystem;

// Parameter values are written as double-quoted YAML scalars so any text survives.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\')
      out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

std::string scenarioText(const ScenarioFile& s) {
  std::string text = "# Bulldozer Studio scenario\n";
  text += "map: " + quoted(s.map) + "\n";
  if (s.start)
    text += "start: " + yamlio::pointText(*s.start) + "\n";
  if (s.goal)
    text += "goal: " + yamlio::pointText(*s.goal) + "\n";
  if (s.datum)
    text += "datum: " + yamlio::datumText(*s.datum) + "\n";
  if (!s.robot.empty())
    text += "robot: " + quoted(s.robot) + "\n";
  if (!s.planner.empty())
    text += "planner: " + quoted(s.planner) + "\n";
  if (!s.parameters.values().empty()) {
    text += "parameters:\n";
    for (const auto& [name, value] : s.parameters.values()) {
      text += "  " + quoted(name) + ": " + quoted(value) + "\n";
    }
  }
  return text;
}

}  // namespace

ScenarioFile readScenarioFile(const std::string& path) {
  const YAML::Node root = yamlio::loadMappingFile(path);
  for (const auto& entry : root) {
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "?";
    if (key != "map" && key != "start" && key != "goal" && key != "datum" && key != "robot" &&
        key != "planner" && key != "parameters") {
      throw InputError(yamlio::where(path, entry.first) + "unknown key '" + key +
                       "' (expected map, start, goal, datum, robot, planner, parameters)");
    }
  }
  ScenarioFile s;
  s.map = yamlio::readString(root["map"], path, "map");
  if (s.map.empty())
    throw InputError(yamlio::where(path, root["map"]) + "map: empty file name");
  s.start = yamlio::readOptionalPoint(root, path, "start");
  s.goal = yamlio::readOptionalPoint(root, path, "goal");
  s.datum = yamlio::readOptionalDatum(root, path, "datum");
  if (root["robot"].IsDefined() && !root["robot"].IsNull())
    s.robot = yamlio::readString(root["robot"], path, "robot");
  if (root["planner"].IsDefined() && !root["planner"].IsNull()) {
    s.planner = yamlio::readString(root["planner"], path, "planner");
  }
  const YAML::Node parameters = root["parameters"];
  if (parameters.IsDefined() && !parameters.IsNull()) {
    if (!parameters.IsMap()) {
      throw InputError(yamlio::where(path, parameters) +
                       "parameters: expected a mapping of name: value");
    }
    for (const auto& entry : parameters) {
      const std::string name = yamlio::readString(entry.first, path, "parameters");
      s.parameters.set(name, yamlio::readString(entry.second, path, "parameters." + name));
    }
  }
  return s;
}

LoadedMap loadScenario(const std::string& scenarioPath, const MapLoadOptions& options) {
  const ScenarioFile s = readScenarioFile(scenarioPath);
  const fs::path mapPath = fs::path(s.map).is_absolute()
                               ? fs::path(s.map)
                               : fs::path(scenarioPath).parent_path() / s.map;
  if (detectMapFormat(mapPath.string()) == MapFormat::Scenario) {
    throw InputError(scenarioPath + ": map: '" + s.map +
                     "' is itself a scenario file; a scenario must name a map");
  }
  LoadedMap loaded;
  try {
    loaded = loadMap(mapPath.string(), options);
  } catch (const InputError& e) {
    throw InputError(scenarioPath + ": map: " + e.what());
  }
  if (s.start) {
    checkInsideMap(loaded.grid, *s.start, scenarioPath, "start");
    loaded.start = s.start;
  }
  if (s.goal) {
    checkInsideMap(loaded.grid, *s.goal, scenarioPath, "goal");
    loaded.goal = s.goal;
  }
  if (s.datum)
    loaded.grid.setDatum(s.datum);
  if (!s.robot.empty())
    loaded.robot = s.robot;
  loaded.planner = s.planner;
  loaded.parameters = s.parameters;
  loaded.path = scenarioPath;
  loaded.mapPath = mapPath.string();
  loaded.format = MapFormat::Scenario;
  return loaded;
}

void saveScenarioFile(const std::string& scenarioPath, const ScenarioFile& scenario) {
  writeFileAtomically(scenarioPath, scenarioText(scenario));
}

void saveScenario(const std::string& scenarioPath, const OccupancyGrid& grid,
                  std::optional<Point2> start, std::optional<Point2> goal,
                  const std::string& planner, const ParameterSet& parameters) {
  const fs::path path(scenarioPath);
  const fs::path mapYaml = path.parent_path() / (path.stem().string() + "_map.yaml");
  std::vector<PendingFile> files = rosMapFiles(grid, mapYaml.string(), start, goal);
  ScenarioFile s;
  s.map = mapYaml.filename().string();
  s.start = start;
  s.goal = goal;
  s.planner = planner;
  s.parameters = parameters;
  files.push_back(PendingFile{scenarioPath, scenarioText(s)});
  writeFilesAtomically(files);
}

}  // namespace bd
