// SPDX-License-Identifier: MIT
// Every truncation and many seeded corruptions of valid map files: loadMap throws InputError naming
// the file, or loads a map; a truncation that loads gives exactly what the kept text says (below);
// it never crashes or throws anything else.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>

#include "planner/map/map_io.h"
#include "planner/map/ros_map_io.h"
#include "test_files.h"

namespace bd {
namespace {

using testing::readText;
using testing::TempDir;
using testing::writeText;

// Loads `path` and checks the outcome; `mustName` is the file the error message must mention.
void expectLoadsOrInputError(const std::string& path, const std::string& mustName,
                             const std::string& what) {
  try {
    const LoadedMap m = loadMap(path);
    EXPECT_GT(m.grid.width(), 0) << what;
    EXPECT_GT(m.grid.height(), 0) << what;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(mustName), std::string::npos) << what << ": " << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": not an InputError: " << e.what();
  }
}

class MalformedFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    OccupancyGrid grid(7, 5, 0.1, MapOrigin{1, 2, 0.5});
    grid.setState(2, 3, CellState::Occupied);
    grid.setState(4, 1, CellState::Unknown);
    saveRosMap(grid, m_dir.file("m.yaml"), Point2{0.5, 0.5}, Point2{6.5, 4.5});
    writeText(m_dir.file("s.yaml"),
              "map: m.yaml\nstart: [1.5, 1.5]\nplanner: bulldozer\nparameters:\n  block: 5\n");
    writeText(m_dir.file("g.map"), "type octile\nheight 3\nwidth 4\nmap\n.@..\n.T.S\nGG..\n");
  }
  TempDir m_dir;
};

// What a loaded map says, field by field, to compare a truncated file's load with the intact one.
using Fields = std::map<std::string, std::string>;

Fields fieldsOf(const LoadedMap& m) {
  auto point = [](const std::optional<Point2>& p) {
    return p ? std::to_string(p->x) + "," + std::to_string(p->y) : std::string("none");
  };
  std::string states = std::to_string(m.grid.width()) + "x" + std::to_string(m.grid.height()) + ":";
  for (int r = 0; r < m.grid.height(); ++r)
    for (int c = 0; c < m.grid.width(); ++c)
      states += std::to_string(int(m.grid.state(c, r)));
  std::string parameters;
  for (const auto& [k, v] : m.parameters.values())
    parameters += k + "=" + v + ";";
  const MapOrigin& o = m.grid.origin();
  return {{"states", states},
          {"resolution", std::to_string(m.grid.resolution())},
          {"origin", std::to_string(o.x) + "," + std::to_string(o.y) + "," + std::to_string(o.yaw)},
          {"start", point(m.start)},
          {"goal", point(m.goal)},
          {"planner", m.planner},
          {"parameters", parameters}};
}

// The fields a YAML key of the intact files decides, and what they are when the key is missing.
struct KeyRule {
  std::set<std::string> fields;
  Fields whenMissing;  // empty: the load cannot succeed without it
};

std::map<std::string, KeyRule> yamlKeys(const std::string& name, const Fields& mapFields) {
  if (name == "m.yaml")
    return {{"image", {{"states"}, {}}},
            {"resolution", {{"resolution"}, {}}},
            {"origin", {{"origin"}, {}}},
            // The saved thresholds, negate and mode are the defaults: the same cells without them.
            {"negate", {{"states"}, {{"states", mapFields.at("states")}}}},
            {"occupied_thresh", {{"states"}, {{"states", mapFields.at("states")}}}},
            {"free_thresh", {{"states"}, {{"states", mapFields.at("states")}}}},
            {"mode", {{"states"}, {{"states", mapFields.at("states")}}}},
            {"start", {{"start"}, {{"start", "none"}}}},
            {"goal", {{"goal"}, {{"goal", "none"}}}}};
  return {{"map", {{"states", "resolution", "origin", "start", "goal"}, {}}},
          {"start", {{"start"}, {{"start", mapFields.at("start")}}}},  // the map's own start
          {"planner", {{"planner"}, {{"planner", ""}}}},
          {"parameters", {{"parameters"}, {{"parameters", ""}}}}};
}

// A YAML file cut at `length`: every key kept whole (its line and the indented lines under it)
// says what it said, every key cut off entirely is missing (its default), the one key that was cut
// may say anything. `mapFields`: what the map file alone loads (a scenario's defaults).
std::string yamlTruncationMismatch(const std::string& name, const std::string& original,
                                   std::size_t length, const Fields& intact,
                                   const Fields& mapFields, const Fields& loaded) {
  const std::map<std::string, KeyRule> keys = yamlKeys(name, mapFields);
  std::set<std::string> cutKeyFields;
  Fields expected = intact;
  for (std::size_t at = 0; at < original.size();) {
    // One entry: a key's line and the indented lines after it.
    std::size_t end = original.find('\n', at);
    while (end + 1 < original.size() && original[end + 1] == ' ')
      end = original.find('\n', end + 1);
    const std::size_t start = at;
    at = end + 1;
    if (original[start] == '#')
      continue;  // a comment says nothing
    const std::string key = original.substr(start, original.find(':', start) - start);
    const KeyRule& rule = keys.at(key);
    if (end < length)
      continue;  // kept whole
    if (start < length) {
      cutKeyFields.insert(rule.fields.begin(), rule.fields.end());
      continue;
    }
    if (rule.whenMissing.empty())
      return "loaded without '" + key + "'";
    for (const auto& [field, value] : rule.whenMissing)
      expected[field] = value;
  }
  std::string out;
  for (const auto& [field, value] : expected)
    if (!cutKeyFields.count(field) && loaded.at(field) != value)
      out += field + " is " + loaded.at(field) + ", expected " + value + "; ";
  return out;
}

// Every prefix of every file: InputError naming the file, or a load. A cut PGM raster or Moving AI
// grid must not load unless nothing but the last newline is gone (then it is the intact map); a cut
// YAML file loads what its kept lines say.
TEST_F(MalformedFiles, EveryTruncationFailsOrLoadsWhatTheKeptTextSays) {
  const std::map<std::string, Fields> intact = {
      {"m.yaml", fieldsOf(loadMap(m_dir.file("m.yaml")))},
      {"s.yaml", fieldsOf(loadMap(m_dir.file("s.yaml")))},
      {"g.map", fieldsOf(loadMap(m_dir.file("g.map")))}};
  ASSERT_EQ(intact.at("s.yaml").at("planner"), "bulldozer");
  ASSERT_EQ(intact.at("s.yaml").at("parameters"), "block=5;");
  ASSERT_NE(intact.at("m.yaml").at("goal"), "none");
  int loads = 0, errors = 0;
  for (const std::string name : {"m.yaml", "m.pgm", "s.yaml", "g.map"}) {
    const std::string original = readText(m_dir.file(name));
    const std::string entry = name == "m.pgm" ? "m.yaml" : name;
    for (std::size_t length = 0; length < original.size(); ++length) {
      writeText(m_dir.file(name), original.substr(0, length));
      const std::string what = name + " cut at " + std::to_string(length);
      try {
        const Fields loaded = fieldsOf(loadMap(m_dir.file(entry)));
        ++loads;
        const bool yaml = name == "m.yaml" || name == "s.yaml";
        if (yaml) {
          EXPECT_EQ(yamlTruncationMismatch(name, original, length, intact.at(entry),
                                           intact.at("m.yaml"), loaded),
                    "")
              << what;
        } else {
          EXPECT_EQ(length, original.size() - 1) << what << ": a cut raster loaded";
          EXPECT_EQ(loaded, intact.at(entry)) << what;
        }
      } catch (const InputError& e) {
        ++errors;
        EXPECT_NE(std::string(e.what()).find(m_dir.file(entry)), std::string::npos)
            << what << ": " << e.what();
      } catch (const std::exception& e) {
        ADD_FAILURE() << what << ": not an InputError: " << e.what();
      }
    }
    writeText(m_dir.file(name), original);
  }
  std::printf("truncations: %d loaded, %d refused\n", loads, errors);
  EXPECT_GT(loads, 0);
  EXPECT_GT(errors, 0);
}

TEST_F(MalformedFiles, SeededCorruptionsAreHandled) {
  std::mt19937 rng(99);
  const std::string printable = " \t\n:[],-.0123456789abcxyz@#\"'{}";
  for (const std::string name : {"m.yaml", "m.pgm", "s.yaml", "g.map"}) {
    const std::string original = readText(m_dir.file(name));
    for (int trial = 0; trial < 150; ++trial) {
      std::string bytes = original;
      const int edits = 1 + static_cast<int>(rng() % 3);
      for (int e = 0; e < edits; ++e) {
        const std::size_t at = rng() % bytes.size();
        const char c =
            name == "m.pgm" ? static_cast<char>(rng() % 256) : printable[rng() % printable.size()];
        bytes[at] = c;
      }
      writeText(m_dir.file(name), bytes);
      const std::string entry = name == "m.pgm" ? "m.yaml" : name;
      expectLoadsOrInputError(m_dir.file(entry), m_dir.file(entry),
                              name + " corruption " + std::to_string(trial));
    }
    writeText(m_dir.file(name), original);
  }
}

}  // namespace
}  // namespace bd
