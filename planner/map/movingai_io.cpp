// SPDX-License-Identifier: MIT
#include "planner/map/movingai_io.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>

#include "planner/core/input_error.h"
#include "planner/map/map_limits.h"

namespace bd {

namespace {

std::ifstream openText(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw InputError(path + ": cannot open file (" + std::strerror(errno) + ")");
  return in;
}

void stripCarriageReturn(std::string& line) {
  if (!line.empty() && line.back() == '\r')
    line.pop_back();
}

std::string at(const std::string& path, int line) {
  return path + ": line " + std::to_string(line) + ": ";
}

template <typename T>
std::optional<T> parseNumber(const std::string& text) {
  T value{};
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size())
    return std::nullopt;
  return value;
}

int parseDimension(const std::string& text, const std::string& path, int line,
                   const std::string& key) {
  const auto v = parseNumber<int>(text);
  if (!v || *v <= 0) {
    throw InputError(at(path, line) + key + ": '" + text + "' is not a positive whole number");
  }
  if (*v > kMaxMapSide) {
    throw InputError(at(path, line) + key + ": " + text + " is larger than the map limit of " +
                     mapLimitText() + " (planner/map/map_limits.h)");
  }
  return *v;
}

std::optional<CellState> terrain(char c) {
  switch (c) {
    case '.':
    case 'G':
    case 'S':
      return CellState::Free;
    case '@':
    case 'O':
    case 'T':
    case 'W':
      return CellState::Occupied;
    default:
      return std::nullopt;
  }
}

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> fields;
  const bool tabs = line.find('\t') != std::string::npos;
  std::string field;
  std::istringstream in(line);
  if (tabs) {
    while (std::getline(in, field, '\t'))
      fields.push_back(field);
  } else {
    while (in >> field)
      fields.push_back(field);
  }
  return fields;
}

}  // namespace

LoadedMap loadMovingAiMap(const std::string& path) {
  std::ifstream in = openText(path);
  std::string line;
  int lineNo = 0;
  int width = -1, height = -1;
  bool sawMap = false;
  while (std::getline(in, line)) {
    ++lineNo;
    stripCarriageReturn(line);
    std::istringstream words(line);
    std::string key, value, extra;
    words >> key;
    if (key.empty())
      continue;
    if (key == "map") {
      sawMap = true;
      break;
    }
    words >> value;
    if (words >> extra)
      throw InputError(at(path, lineNo) + "unexpected text '" + extra + "'");
    if (key == "type")
      continue;  // "octile"; the grid is the same for every type
    if (key == "height") {
      height = parseDimension(value, path, lineNo, "height");
    } else if (key == "width") {
      width = parseDimension(value, path, lineNo, "width");
    } else {
      throw InputError(at(path, lineNo) + "unknown header line '" + line +
                       "' (expected type, height, width or map)");
    }
  }
  if (!sawMap)
    throw InputError(path + ": no 'map' line: not a Moving AI map or truncated header");
  if (height < 0)
    throw InputError(path + ": missing 'height' in the header");
  if (width < 0)
    throw InputError(path + ": missing 'width' in the header");
  checkMapSize(width, height, path);

  LoadedMap loaded;
  loaded.grid = OccupancyGrid(width, height, 1.0);
  int row = 0;
  while (row < height && std::getline(in, line)) {
    ++lineNo;
    stripCarriageReturn(line);
    if (static_cast<int>(line.size()) != width) {
      throw InputError(at(path, lineNo) + "row " + std::to_string(row) + " has " +
                       std::to_string(line.size()) + " characters, the header says width " +
                       std::to_string(width));
    }
    for (int c = 0; c < width; ++c) {
      const auto s = terrain(line[c]);
      if (!s) {
        throw InputError(at(path, lineNo) + "column " + std::to_string(c + 1) +
                         ": unknown terrain character '" + std::string(1, line[c]) + "'");
      }
      loaded.grid.setState(c, row, *s);
    }
    ++row;
  }
  if (row < height) {
    throw InputError(path + ": truncated: the header says height " + std::to_string(height) +
                     " but only " + std::to_string(row) + " rows follow 'map'");
  }
  while (std::getline(in, line)) {
    ++lineNo;
    stripCarriageReturn(line);
    if (line.find_first_not_of(" \t") != std::string::npos) {
      throw InputError(at(path, lineNo) + "more rows than the header's height " +
                       std::to_string(height));
    }
  }
  loaded.path = path;
  loaded.mapPath = path;
  loaded.format = MapFormat::MovingAi;
  return loaded;
}

std::vector<MovingAiQuery> loadMovingAiScenarios(const std::string& scenPath) {
  std::ifstream in = openText(scenPath);
  std::vector<MovingAiQuery> queries;
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    stripCarriageReturn(line);
    if (line.find_first_not_of(" \t") == std::string::npos)
      continue;
    if (lineNo == 1 && line.rfind("version", 0) == 0)
      continue;
    const std::vector<std::string> f = splitFields(line);
    if (f.size() != 9) {
      throw InputError(at(scenPath, lineNo) + "expected 9 fields (bucket map width height " +
                       "start_x start_y goal_x goal_y optimal_length), found " +
                       std::to_string(f.size()));
    }
    static const char* const names[] = {"bucket",  "map",     "width",  "height",
                                        "start_x", "start_y", "goal_x", "goal_y"};
    int numbers[8] = {};
    for (int k = 0; k < 8; ++k) {
      if (k == 1)
        continue;
      const auto v = parseNumber<int>(f[k]);
      if (!v || *v < 0) {
        throw InputError(at(scenPath, lineNo) + names[k] + ": '" + f[k] +
                         "' is not a whole number >= 0");
      }
      numbers[k] = *v;
    }
    const auto optimal = parseNumber<double>(f[8]);
    if (!optimal || !std::isfinite(*optimal) || *optimal < 0.0) {
      throw InputError(at(scenPath, lineNo) + "optimal_length: '" + f[8] +
                       "' is not a number >= 0");
    }
    MovingAiQuery q;
    q.bucket = numbers[0];
    q.map = f[1];
    q.width = numbers[2];
    q.height = numbers[3];
    q.startCell = {numbers[4], numbers[5]};
    q.goalCell = {numbers[6], numbers[7]};
    for (const Cell c : {q.startCell, q.goalCell}) {
      if (c.col >= q.width || c.row >= q.height) {
        throw InputError(at(scenPath, lineNo) + "cell (" + std::to_string(c.col) + ", " +
                         std::to_string(c.row) + ") lies outside the " + std::to_string(q.width) +
                         "x" + std::to_string(q.height) + " map");
      }
    }
    q.start = centreOf(q.startCell);
    q.goal = centreOf(q.goalCell);
    q.optimalLength = *optimal;
    queries.push_back(q);
  }
  if (queries.empty())
    throw InputError(scenPath + ": no queries in the scenario file");
  return queries;
}

}  // namespace bd
