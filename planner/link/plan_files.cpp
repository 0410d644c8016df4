// SPDX-License-Identifier: MIT
// Over 500 lines on purpose: both mission-file formats, reader and writer, in one place, because
// they share every check (item count, finite latitudes / longitudes, frames, the degE7 rounding
// encodeMission uses) and PROTOCOL.md's "Mission files" reads against this one file; the sections
// (shared checks, QGC WPL, QGroundControl plan, the public functions) are marked.
#include "planner/link/plan_files.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string_view>

#include "planner/core/input_error.h"
#include "planner/link/messages.h"
#include "planner/link/mission_items.h"
#include "planner/map/atomic_file.h"

namespace bd::mav {

namespace {

using Json = nlohmann::json;  // std::map objects: keys in byte order, as QGroundControl writes them

// What every file we write says (PROTOCOL.md, "Mission files").
constexpr const char* kGroundStation = "Bulldozer Studio";
constexpr int kPlanFileVersion = 1;       // QGroundControl's kPlanFileVersion: it reads only 1
constexpr int kMissionObjectVersion = 2;  // "Current version is 2"
constexpr int kFenceAndRallyVersion = 2;  // the empty sections QGroundControl's own plans hold
constexpr int kAltitudeModeRelative = 1;  // QGroundControl's AltMode Relative = frame 3
constexpr int kCruiseSpeed = 15;          // QGroundControl's defaults (m/s), for its estimates
constexpr int kHoverSpeed = 5;
constexpr int kWaypointFrame = MAV_FRAME_GLOBAL_RELATIVE_ALT;  // 3: altitude 0 m above home
constexpr int kHomeFrame = MAV_FRAME_GLOBAL;                   // 0: Mission Planner's home line
constexpr const char* kOnlyWaypoints = "only NAV_WAYPOINT (16) items become path points";

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// The MAV_CMDs a mission file commonly holds (common.xml), for the messages.
struct CommandName {
  long command;
  const char* name;
};
constexpr CommandName kCommandNames[] = {
    {16, "NAV_WAYPOINT"},     {17, "NAV_LOITER_UNLIM"},       {18, "NAV_LOITER_TURNS"},
    {19, "NAV_LOITER_TIME"},  {20, "NAV_RETURN_TO_LAUNCH"},   {21, "NAV_LAND"},
    {22, "NAV_TAKEOFF"},      {82, "NAV_SPLINE_WAYPOINT"},    {93, "NAV_DELAY"},
    {112, "CONDITION_DELAY"}, {114, "CONDITION_DISTANCE"},    {115, "CONDITION_YAW"},
    {177, "DO_JUMP"},         {178, "DO_CHANGE_SPEED"},       {179, "DO_SET_HOME"},
    {181, "DO_SET_RELAY"},    {183, "DO_SET_SERVO"},          {189, "DO_LAND_START"},
    {201, "DO_SET_ROI"},      {206, "DO_SET_CAM_TRIGG_DIST"},
};

std::string commandText(long command) {
  for (const CommandName& c : kCommandNames)
    if (c.command == command)
      return std::string(c.name) + " (" + std::to_string(command) + ")";
  return "command " + std::to_string(command);
}

std::string frameText(long frame) {
  static const char* const names[] = {"MAV_FRAME_GLOBAL",
                                      "MAV_FRAME_LOCAL_NED",
                                      "MAV_FRAME_MISSION",
                                      "MAV_FRAME_GLOBAL_RELATIVE_ALT",
                                      "MAV_FRAME_LOCAL_ENU",
                                      "MAV_FRAME_GLOBAL_INT",
                                      "MAV_FRAME_GLOBAL_RELATIVE_ALT_INT",
                                      "MAV_FRAME_LOCAL_OFFSET_NED",
                                      "MAV_FRAME_BODY_NED",
                                      "MAV_FRAME_BODY_OFFSET_NED",
                                      "MAV_FRAME_GLOBAL_TERRAIN_ALT",
                                      "MAV_FRAME_GLOBAL_TERRAIN_ALT_INT"};
  std::string text = "frame " + std::to_string(frame);
  if (frame >= 0 && frame < static_cast<long>(std::size(names)))
    text += std::string(" (") + names[frame] + ")";
  return text;
}

// A NAV_WAYPOINT item in a frame that is not latitude / longitude.
std::string notGlobal(long frame) {
  return "NAV_WAYPOINT (16) in " + frameText(frame) +
         " is not a latitude / longitude: only the global frames 0, 3, 5, 6, 10 and 11 can be "
         "imported";
}

// ------------------------------------------------------------------------------------------------
// Writing

// The path as the mission's items hold it: encodeMission's degE7 rounding, back in degrees (an
// int32 over 1e7 is the double nearest that 7-decimal number, so it prints as one).
std::vector<GeoPoint> missionPoints(const std::vector<Point2>& worldPath, const GeoDatum& datum) {
  if (worldPath.empty())
    throw InputError("a mission file needs a path: the path is empty");
  for (std::size_t i = 0; i < worldPath.size(); ++i) {
    if (!std::isfinite(worldPath[i].x) || !std::isfinite(worldPath[i].y))
      throw InputError("waypoint " + std::to_string(i) + ": (" + std::to_string(worldPath[i].x) +
                       ", " + std::to_string(worldPath[i].y) + ") m is not a finite point");
  }
  MissionEncoding encoding;
  encoding.frame = MissionFrame::Global;
  encoding.datum = datum;
  const std::vector<MissionItemInt> items = encodeMission(worldPath, encoding);
  std::vector<GeoPoint> points;
  points.reserve(items.size());
  for (const MissionItemInt& item : items)
    points.push_back({item.x / kDegE7, item.y / kDegE7});
  return points;
}

// A whole number as a JSON integer (QGroundControl writes 0, not 0.0).
Json jsonNumber(double v) {
  if (v == std::trunc(v) && std::fabs(v) < 1e15)
    return static_cast<std::int64_t>(v);
  return v;
}

// Fixed decimals in the C locale (std::to_chars ignores the locale, which Qt sets from the
// environment), zero without a sign.
std::string fixed(double v, int decimals) {
  char buffer[64];
  const auto [end, error] =
      std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::fixed, decimals);
  std::string text(buffer, error == std::errc() ? end : buffer);
  if (!text.empty() && text.front() == '-' && text.find_first_not_of("-0.") == std::string::npos)
    text.erase(0, 1);
  return text;
}

// ------------------------------------------------------------------------------------------------
// Reading: shared

std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n\v\f");
  if (b == std::string_view::npos)
    return {};
  return s.substr(b, s.find_last_not_of(" \t\r\n\v\f") - b + 1);
}

std::string_view withoutBom(std::string_view s) {
  return s.substr(0, 3) == "\xEF\xBB\xBF" ? s.substr(3) : s;
}

// Text from the file as a message shows it: quoted, one line, at most 40 characters.
std::string quoted(std::string_view s) {
  std::string out = "'";
  for (std::size_t i = 0; i < s.size() && i < 40; ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    out += c < 0x20 || c == 0x7F ? '?' : static_cast<char>(c);
  }
  return out + (s.size() > 40 ? "...'" : "'");
}

bool validLatitude(double v) {
  return std::isfinite(v) && v >= -90.0 && v <= 90.0;
}
bool validLongitude(double v) {
  return std::isfinite(v) && v >= -180.0 && v <= 180.0;
}

void placeOnMap(MissionFile& mission, const std::optional<GeoDatum>& datum,
                const std::string& file) {
  if (!datum)
    throw InputError(file +
                     ": the waypoints are latitude / longitude: placing them on the map needs the "
                     "map's geodetic datum (set it in the map, or give --datum LAT,LON[,HEADING])");
  const LocalTangentPlane plane(*datum);
  mission.worldPath.reserve(mission.waypoints.size());
  for (const GeoPoint& g : mission.waypoints)
    mission.worldPath.push_back(plane.toMap(g));
}

void checkItemCount(std::size_t items, const std::string& file) {
  if (items > kMaxMissionItems)
    throw InputError(file + ": " + std::to_string(items) + " items: a mission holds at most " +
                     std::to_string(kMaxMissionItems));
}

// ------------------------------------------------------------------------------------------------
// Reading: QGC WPL 110

constexpr const char* kFieldNames[12] = {"INDEX",
                                         "CURRENT WP",
                                         "COORD FRAME",
                                         "COMMAND",
                                         "PARAM1",
                                         "PARAM2",
                                         "PARAM3",
                                         "PARAM4",
                                         "PARAM5 (latitude)",
                                         "PARAM6 (longitude)",
                                         "PARAM7 (altitude)",
                                         "AUTOCONTINUE"};

// Runs of tabs, spaces and commas separate fields (Mission Planner's reader accepts all three).
std::vector<std::string_view> splitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    const auto start = line.find_first_not_of(" \t,", i);
    if (start == std::string_view::npos)
      break;
    auto end = line.find_first_of(" \t,", start);
    if (end == std::string_view::npos)
      end = line.size();
    fields.push_back(line.substr(start, end - start));
    i = end;
  }
  return fields;
}

class WplLine {
 public:
  WplLine(std::string at, std::vector<std::string_view> fields)
      : m_at(std::move(at)), m_fields(std::move(fields)) {}

  long whole(int field, long maximum) const {
    const std::string_view t = m_fields[field];
    long value = -1;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
    if (ec != std::errc() || ptr != t.data() + t.size() || value < 0 || value > maximum)
      throw InputError(m_at + kFieldNames[field] + ": " + quoted(t) +
                       " is not a whole number in 0.." + std::to_string(maximum));
    return value;
  }
  bool flag(int field) const {
    const std::string_view t = m_fields[field];
    if (t != "0" && t != "1")
      throw InputError(m_at + kFieldNames[field] + ": " + quoted(t) + " is not 0 or 1");
    return t == "1";
  }
  double number(int field) const {
    std::string_view t = m_fields[field];
    if (t.size() > 1 && t.front() == '+')
      t.remove_prefix(1);
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
    if (ec != std::errc() || ptr != t.data() + t.size())
      throw InputError(m_at + kFieldNames[field] + ": " + quoted(m_fields[field]) +
                       " is not a number");
    return value;
  }
  // PARAM5 / PARAM6 of a waypoint: a finite latitude / longitude in range.
  double coordinate(int field) const {
    const double v = number(field);
    const bool latitude = field == 8;
    if (!(latitude ? validLatitude(v) : validLongitude(v)))
      throw InputError(
          m_at + kFieldNames[field] + ": " + std::string(m_fields[field].substr(0, 40)) +
          (latitude ? " is not a latitude in [-90, 90]" : " is not a longitude in [-180, 180]"));
    return v;
  }

 private:
  std::string m_at;
  std::vector<std::string_view> m_fields;
};

MissionFile parseWaypoints(std::string_view text, const std::string& file) {
  MissionFile mission;
  mission.kind = MissionFileKind::Waypoints;
  std::vector<std::string_view> lines;
  for (std::size_t start = 0; start < text.size();) {
    auto end = text.find('\n', start);
    if (end == std::string_view::npos)
      end = text.size();
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  const std::string_view header = lines.empty() ? std::string_view() : trim(lines[0]);
  const std::vector<std::string_view> words = splitFields(header);
  if (words.size() != 3 || words[0] != "QGC" || words[1] != "WPL" || words[2] != "110") {
    throw InputError(file + ": line 1: expected 'QGC WPL 110', found " +
                     (text.empty()     ? std::string("an empty file")
                      : header.empty() ? std::string("an empty line")
                                       : quoted(header)));
  }
  long expected = 0;  // the next INDEX: 0 is home, then the items
  for (std::size_t n = 1; n < lines.size(); ++n) {
    const std::string_view t = trim(lines[n]);
    if (t.empty() || t.front() == '#')
      continue;
    const std::string at = file + ": line " + std::to_string(n + 1) + ": ";
    std::vector<std::string_view> fields = splitFields(t);
    if (fields.size() != 12)
      throw InputError(at +
                       "expected 12 fields (INDEX, CURRENT WP, COORD FRAME, COMMAND, "
                       "PARAM1..PARAM7, AUTOCONTINUE), found " +
                       std::to_string(fields.size()));
    const WplLine line(at, std::move(fields));
    const long index = line.whole(0, 65535);
    if (index != expected)
      throw InputError(at + "INDEX: " + std::to_string(index) + ", expected " +
                       std::to_string(expected) +
                       " (the lines are numbered 0, 1, 2, ... in order)");
    ++expected;
    line.flag(1);
    const long frame = line.whole(2, 255);
    const long command = line.whole(3, 65535);
    for (int p = 4; p <= 10; ++p)
      line.number(p);
    line.flag(11);
    if (index == 0) {  // home: ArduPilot's seq 0, not a path point
      const double lat = line.number(8), lon = line.number(9);
      if (validLatitude(lat) && validLongitude(lon))
        mission.home = GeoPoint{lat, lon};
      continue;
    }
    if (command != MAV_CMD_NAV_WAYPOINT) {
      mission.skipped.push_back(at + commandText(command) + " skipped: " + kOnlyWaypoints);
      continue;
    }
    if (!isGlobalFrame(static_cast<std::uint8_t>(frame)))
      throw InputError(at + kFieldNames[2] + ": " + notGlobal(frame));
    mission.waypoints.push_back({line.coordinate(8), line.coordinate(9)});
  }
  checkItemCount(static_cast<std::size_t>(std::max(0L, expected - 1)), file);
  if (mission.waypoints.empty())
    throw InputError(file +
                     ": no waypoint to import (no NAV_WAYPOINT (16) item after the home "
                     "line)");
  return mission;
}

// ------------------------------------------------------------------------------------------------
// Reading: QGroundControl plan

// A JSON value as a message shows it.
std::string shown(const Json& j) {
  if (j.is_object())
    return "an object";
  if (j.is_array())
    return "an array";
  const std::string text = j.dump();  // escapes control characters: one line
  return text.size() > 40 ? text.substr(0, 40) + "..." : text;
}

// Refuses a key given twice in one object (nlohmann keeps the last silently, and so do
// QGroundControl and Mission Planner: which one the author meant is not in the file).
class DuplicateKeyCheck {
 public:
  explicit DuplicateKeyCheck(std::string file) : m_file(std::move(file)) {}
  bool operator()(int /*depth*/, Json::parse_event_t event, Json& parsed) {
    switch (event) {
      case Json::parse_event_t::object_start:
      case Json::parse_event_t::array_start:
        m_stack.push_back({event == Json::parse_event_t::object_start, childPath(), {}, {}, 0});
        break;
      case Json::parse_event_t::key: {
        Level& top = m_stack.back();
        top.key = parsed.get<std::string>();
        if (!top.keys.insert(top.key).second)
          throw InputError(m_file + ": " + (top.path.empty() ? "" : top.path + ": ") +
                           "duplicate key '" + top.key + "'");
        break;
      }
      case Json::parse_event_t::value:
        if (!m_stack.empty() && !m_stack.back().object)
          ++m_stack.back().index;
        break;
      case Json::parse_event_t::object_end:
      case Json::parse_event_t::array_end:
        m_stack.pop_back();
        break;
    }
    return true;
  }

 private:
  struct Level {
    bool object;
    std::string path;
    std::set<std::string> keys;
    std::string key;
    std::size_t index;
  };
  std::string childPath() {
    if (m_stack.empty())
      return {};
    Level& parent = m_stack.back();
    if (parent.object)
      return parent.path.empty() ? parent.key : parent.path + "." + parent.key;
    return parent.path + "[" + std::to_string(parent.index++) + "]";
  }
  std::string m_file;
  std::vector<Level> m_stack;
};

// nlohmann's reason without its "[json.exception.parse_error.101] parse error at line 1, column
// 2: " prefix, at most 160 characters (it quotes the token it read, which may be long).
std::string jsonReason(const std::string& what) {
  std::string reason = what.substr(what.find(']') == std::string::npos ? 0 : what.find(']') + 1);
  if (const auto column = reason.find("column "); column != std::string::npos) {
    if (const auto colon = reason.find(": ", column); colon != std::string::npos)
      reason = reason.substr(colon + 2);
  }
  reason = std::string(trim(reason));
  return reason.size() > 160 ? reason.substr(0, 160) + "..." : reason;
}

Json parseJson(std::string_view text, const std::string& file) {
  try {
    return Json::parse(text, DuplicateKeyCheck(file));
  } catch (const Json::parse_error& e) {
    const std::size_t upTo = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    const long line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(upTo), '\n');
    throw InputError(file + ": line " + std::to_string(line) + ": not valid JSON (" +
                     jsonReason(e.what()) + ")");
  } catch (const Json::exception& e) {  // a number too large for a double (out_of_range.406)
    throw InputError(file + ": not valid JSON (" + jsonReason(e.what()) + ")");
  }
}

// One object of the plan, with its key path for the messages ("mission.items[3]").
class PlanObject {
 public:
  PlanObject(const Json& object, std::string path, const std::string& file)
      : m_object(object), m_path(std::move(path)), m_file(file) {}

  std::string where(const std::string& key) const {
    return m_file + ": " + (m_path.empty() ? key : m_path + "." + key) + ": ";
  }
  const Json* find(const std::string& key) const {
    const auto it = m_object.find(key);
    return it == m_object.end() ? nullptr : &*it;
  }
  const Json& required(const std::string& key, const std::string& why = {}) const {
    const Json* value = find(key);
    if (!value)
      throw InputError(where(key) + "missing" + why);
    return *value;
  }
  const Json& array(const std::string& key) const {
    const Json& value = required(key);
    if (!value.is_array())
      throw InputError(where(key) + "expected an array, found " + shown(value));
    return value;
  }
  long whole(const std::string& key, long maximum, const char* what) const {
    const Json& value = required(key);
    if (value.is_number_unsigned() && value.get<std::uint64_t>() <= std::uint64_t(maximum))
      return static_cast<long>(value.get<std::uint64_t>());
    if (value.is_number_float()) {
      const double v = value.get<double>();
      if (v >= 0 && v <= maximum && v == std::trunc(v))
        return static_cast<long>(v);
    }
    throw InputError(where(key) + "expected a whole number in 0.." + std::to_string(maximum) +
                     " (" + what + "), found " + shown(value));
  }
  bool flag(const std::string& key) const {
    const Json& value = required(key);
    if (!value.is_boolean())
      throw InputError(where(key) + "expected true or false, found " + shown(value));
    return value.get<bool>();
  }

 private:
  const Json& m_object;
  std::string m_path;
  const std::string& m_file;
};

// A number or null (QGroundControl writes NaN as null); nullopt for null.
std::optional<double> numberOrNull(const Json& value, const std::string& where) {
  if (value.is_null())
    return std::nullopt;
  if (!value.is_number())
    throw InputError(where + "expected a number or null, found " + shown(value));
  return value.get<double>();
}

std::optional<GeoPoint> plannedHome(const PlanObject& mission, const std::string& file) {
  const Json* home = mission.find("plannedHomePosition");
  if (!home)
    return std::nullopt;
  const std::string at = mission.where("plannedHomePosition");
  if (!home->is_array() || home->size() != 3)
    throw InputError(at + "expected [latitude, longitude, altitude], found " + shown(*home));
  std::optional<double> values[3];
  for (std::size_t i = 0; i < 3; ++i)
    values[i] = numberOrNull((*home)[i],
                             file + ": mission.plannedHomePosition[" + std::to_string(i) + "]: ");
  if (!values[0] || !values[1])
    return std::nullopt;  // QGroundControl's "unknown"
  if (!validLatitude(*values[0]))
    throw InputError(file + ": mission.plannedHomePosition[0]: " + shown((*home)[0]) +
                     " is not a latitude in [-90, 90]");
  if (!validLongitude(*values[1]))
    throw InputError(file + ": mission.plannedHomePosition[1]: " + shown((*home)[1]) +
                     " is not a longitude in [-180, 180]");
  return GeoPoint{*values[0], *values[1]};
}

// The notes for a plan's geofence and rally points (kept by the file, not by a path).
void noteSections(const Json& root, MissionFile& mission, const std::string& file) {
  const auto count = [](const Json& section, const char* key) -> std::size_t {
    const auto it = section.find(key);
    return it != section.end() && it->is_array() ? it->size() : 0;
  };
  const auto plural = [](std::size_t n, const std::string& word) {
    return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
  };
  if (const auto fence = root.find("geoFence"); fence != root.end() && fence->is_object()) {
    const std::size_t polygons = count(*fence, "polygons"), circles = count(*fence, "circles");
    if (polygons + circles > 0)
      mission.skipped.push_back(file + ": geoFence: " + plural(polygons, "polygon") + " and " +
                                plural(circles, "circle") +
                                " not imported (a path holds no fence)");
  }
  if (const auto rally = root.find("rallyPoints"); rally != root.end() && rally->is_object()) {
    if (const std::size_t points = count(*rally, "points"); points > 0)
      mission.skipped.push_back(file + ": rallyPoints: " + plural(points, "point") +
                                " not imported (a path holds no rally point)");
  }
}

void readPlanItem(const Json& item, std::size_t i, MissionFile& mission, const std::string& file) {
  const std::string path = "mission.items[" + std::to_string(i) + "]";
  if (!item.is_object())
    throw InputError(file + ": " + path + ": expected an object, found " + shown(item));
  const PlanObject object(item, path, file);
  const Json& type = object.required("type");
  if (!type.is_string())
    throw InputError(object.where("type") + "expected a string, found " + shown(type));
  if (type == "ComplexItem") {
    const Json* kind = object.find("complexItemType");
    const std::string name = kind && kind->is_string() ? kind->get<std::string>() : "?";
    throw InputError(file + ": " + path + ": ComplexItem (" + name +
                     ") is not a waypoint: only SimpleItem NAV_WAYPOINT (16) items can be "
                     "imported");
  }
  if (type != "SimpleItem")
    throw InputError(object.where("type") + "expected \"SimpleItem\", found " + shown(type));
  const long command = object.whole("command", 65535, "a MAV_CMD");
  const long frame = object.whole("frame", 255, "a MAV_FRAME");
  object.flag("autoContinue");
  const Json& params = object.array("params");
  if (params.size() != 7)
    throw InputError(object.where("params") + "expected 7 values, found " +
                     std::to_string(params.size()));
  std::optional<double> values[7];
  for (std::size_t p = 0; p < 7; ++p)
    values[p] =
        numberOrNull(params[p], file + ": " + path + ".params[" + std::to_string(p) + "]: ");
  if (command != MAV_CMD_NAV_WAYPOINT) {
    mission.skipped.push_back(file + ": " + path + ": " + commandText(command) +
                              " skipped: " + kOnlyWaypoints);
    return;
  }
  if (!isGlobalFrame(static_cast<std::uint8_t>(frame)))
    throw InputError(object.where("frame") + notGlobal(frame));
  const auto coordinate = [&](std::size_t p, bool latitude) {
    const std::string at = file + ": " + path + ".params[" + std::to_string(p) + "]: ";
    if (!values[p])
      throw InputError(at + (latitude ? "the latitude" : "the longitude") +
                       " is null: a waypoint needs one");
    if (!(latitude ? validLatitude(*values[p]) : validLongitude(*values[p])))
      throw InputError(
          at + shown(params[p]) +
          (latitude ? " is not a latitude in [-90, 90]" : " is not a longitude in [-180, 180]"));
    return *values[p];
  };
  const double lat = coordinate(4, true);
  mission.waypoints.push_back({lat, coordinate(5, false)});
}

MissionFile parsePlan(std::string_view text, const std::string& file) {
  const Json root = parseJson(text, file);
  if (!root.is_object())
    throw InputError(file + ": expected a JSON object (a QGroundControl plan), found " +
                     shown(root));
  const PlanObject plan(root, "", file);
  const Json& fileType = plan.required("fileType",
                                       " (a QGroundControl plan says \"fileType\": "
                                       "\"Plan\")");
  if (fileType != "Plan")
    throw InputError(plan.where("fileType") + "expected \"Plan\", found " + shown(fileType));
  const Json& version = plan.required("version");
  if (!version.is_number() || version.get<double>() != kPlanFileVersion)
    throw InputError(plan.where("version") + "expected " + std::to_string(kPlanFileVersion) +
                     " (the plan file version QGroundControl reads), found " + shown(version));
  const Json& missionJson = plan.required("mission");
  if (!missionJson.is_object())
    throw InputError(plan.where("mission") + "expected an object, found " + shown(missionJson));
  const PlanObject missionObject(missionJson, "mission", file);

  MissionFile mission;
  mission.kind = MissionFileKind::QgcPlan;
  mission.home = plannedHome(missionObject, file);
  const Json& items = missionObject.array("items");
  checkItemCount(items.size(), file);
  for (std::size_t i = 0; i < items.size(); ++i)
    readPlanItem(items[i], i, mission, file);
  noteSections(root, mission, file);
  if (mission.waypoints.empty())
    throw InputError(file +
                     ": no waypoint to import (no SimpleItem NAV_WAYPOINT (16) in "
                     "mission.items)");
  return mission;
}

}  // namespace

// ------------------------------------------------------------------------------------------------

const char* missionFileKindName(MissionFileKind kind) {
  return kind == MissionFileKind::QgcPlan ? "QGroundControl plan" : "QGC WPL 110";
}

std::optional<MissionFileKind> missionFileKindOf(const std::string& path) {
  const std::string extension = lower(std::filesystem::path(path).extension().string());
  if (extension == ".plan")
    return MissionFileKind::QgcPlan;
  if (extension == ".waypoints")
    return MissionFileKind::Waypoints;
  return std::nullopt;
}

std::string formatQgcPlan(const std::vector<Point2>& worldPath, const GeoDatum& datum,
                          Autopilot autopilot) {
  const std::vector<GeoPoint> points = missionPoints(worldPath, datum);
  Json items = Json::array();
  for (std::size_t i = 0; i < points.size(); ++i) {
    Json item = Json::object();
    item["AMSLAltAboveTerrain"] = nullptr;
    item["Altitude"] = 0;
    item["AltitudeMode"] = kAltitudeModeRelative;
    item["autoContinue"] = true;
    item["command"] = static_cast<int>(MAV_CMD_NAV_WAYPOINT);
    item["doJumpId"] = i + 1;  // QGroundControl's sequence numbers: home is 0
    item["frame"] = kWaypointFrame;
    // hold 0 s, acceptance radius 0 (the vehicle's own), pass-through 0, yaw NaN (unchanged)
    item["params"] = Json::array(
        {0, 0, 0, nullptr, jsonNumber(points[i].latitude), jsonNumber(points[i].longitude), 0});
    item["type"] = "SimpleItem";
    items.push_back(std::move(item));
  }
  Json mission = Json::object();
  mission["cruiseSpeed"] = kCruiseSpeed;
  mission["firmwareType"] = static_cast<int>(heartbeatAutopilotOf(autopilot));
  mission["globalPlanAltitudeMode"] = kAltitudeModeRelative;
  mission["hoverSpeed"] = kHoverSpeed;
  mission["items"] = std::move(items);
  mission["plannedHomePosition"] =
      Json::array({jsonNumber(points.front().latitude), jsonNumber(points.front().longitude), 0});
  mission["vehicleType"] = static_cast<int>(MAV_TYPE_GROUND_ROVER);
  mission["version"] = kMissionObjectVersion;

  Json plan = Json::object();
  plan["fileType"] = "Plan";
  plan["geoFence"] = {
      {"circles", Json::array()}, {"polygons", Json::array()}, {"version", kFenceAndRallyVersion}};
  plan["groundStation"] = kGroundStation;
  plan["mission"] = std::move(mission);
  plan["rallyPoints"] = {{"points", Json::array()}, {"version", kFenceAndRallyVersion}};
  plan["version"] = kPlanFileVersion;
  return plan.dump(4) + "\n";
}

std::string formatWaypointFile(const std::vector<Point2>& worldPath, const GeoDatum& datum) {
  const std::vector<GeoPoint> points = missionPoints(worldPath, datum);
  // Mission Planner's savewaypoints(): home with 6 decimals, items' params and lat/lon with 8,
  // their altitude with 6.
  // (appended field by field: GCC 12 warns falsely (-Wrestrict) about "\t" + std::string)
  std::string out = "QGC WPL 110\n";
  const auto line = [&out](std::initializer_list<std::string> fields) {
    for (const std::string& field : fields) {
      out += field;
      out += '\t';
    }
    out.back() = '\n';
  };
  const std::string zero = fixed(0.0, 8);
  line({"0", "1", std::to_string(kHomeFrame), "16", "0", "0", "0", "0",
        fixed(points.front().latitude, 6), fixed(points.front().longitude, 6), fixed(0.0, 6), "1"});
  for (std::size_t i = 0; i < points.size(); ++i) {
    line({std::to_string(i + 1), "0", std::to_string(kWaypointFrame), "16", zero, zero, zero, zero,
          fixed(points[i].latitude, 8), fixed(points[i].longitude, 8), fixed(0.0, 6), "1"});
  }
  return out;
}

void writeQgcPlan(const std::string& path, const std::vector<Point2>& worldPath,
                  const GeoDatum& datum, Autopilot autopilot) {
  writeFileAtomically(path, formatQgcPlan(worldPath, datum, autopilot));
}

void writeWaypointFile(const std::string& path, const std::vector<Point2>& worldPath,
                       const GeoDatum& datum) {
  writeFileAtomically(path, formatWaypointFile(worldPath, datum));
}

MissionFile parseMissionFile(const std::string& text, const std::string& fileName,
                             const std::optional<GeoDatum>& datum) {
  if (text.size() > kMaxMissionFileBytes)
    throw InputError(fileName + ": " + std::to_string(text.size()) +
                     " bytes is larger than the limit of " + std::to_string(kMaxMissionFileBytes) +
                     " bytes for a mission file");
  std::optional<MissionFileKind> kind = missionFileKindOf(fileName);
  if (!kind) {
    const std::string_view body = trim(withoutBom(text));
    kind = !body.empty() && body.front() == '{' ? MissionFileKind::QgcPlan
                                                : MissionFileKind::Waypoints;
  }
  MissionFile mission = *kind == MissionFileKind::QgcPlan
                            ? parsePlan(text, fileName)
                            : parseWaypoints(withoutBom(text), fileName);
  placeOnMap(mission, datum, fileName);
  return mission;
}

MissionFile readMissionFile(const std::string& path, const std::optional<GeoDatum>& datum) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path + ": is a directory, not a mission file");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(path + ": cannot open file (" + std::strerror(errno) + ")");
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxMissionFileBytes)
    throw InputError(path + ": " + std::to_string(size) + " bytes is larger than the limit of " +
                     std::to_string(kMaxMissionFileBytes) + " bytes for a mission file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad())
    throw InputError(path + ": read error");
  return parseMissionFile(text.str(), path, datum);
}

}  // namespace bd::mav
