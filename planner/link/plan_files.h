// SPDX-License-Identifier: MIT
// A planned path as the mission files ground stations open, and such files read back as a path
// (PROTOCOL.md, "Mission files", which cites the ground stations' source for every rule here):
// - QGroundControl's plan (`.plan`, JSON: fileType "Plan", version 1, mission version 2), one
//   SimpleItem NAV_WAYPOINT per path point; QGroundControl and Mission Planner open it.
// - `QGC WPL 110` (`.waypoints`), tab-separated: line 0 the home position, then one
//   NAV_WAYPOINT per path point; Mission Planner, MAVProxy and QGroundControl open it.
// Both are latitude / longitude: the path goes through the map's geodetic datum
// (planner/core/geo_datum.h) and is rounded to degE7 exactly as encodeMission rounds the items it
// uploads, so a file holds the same mission `bulldozer send` sends (PROTOCOL.md gives the bound).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "planner/core/geo_datum.h"
#include "planner/core/geometry.h"
#include "planner/link/autopilot.h"

namespace bd::mav {

enum class MissionFileKind { QgcPlan, Waypoints };
const char* missionFileKindName(MissionFileKind kind);  // "QGroundControl plan", "QGC WPL 110"

// The kind a file name's extension names (case-insensitive): .plan, .waypoints; nullopt for any
// other (a path CSV, say).
std::optional<MissionFileKind> missionFileKindOf(const std::string& path);

// The file's text. Throws InputError for an empty path, a point that is not finite, or more
// points than a mission holds (kMaxMissionItems).
// The plan: keys sorted and indented by 4 as QGroundControl writes them, firmwareType the
// autopilot's MAV_AUTOPILOT (3 ArduPilot, 12 PX4, 0 generic), vehicleType 10 (ground rover),
// plannedHomePosition the path's first point; empty geoFence and rallyPoints (version 2).
std::string formatQgcPlan(const std::vector<Point2>& worldPath, const GeoDatum& datum,
                          Autopilot autopilot);
// The waypoints: Mission Planner's layout and decimals (home 6, items 8; LF line ends); line 0 the
// path's first point as home (frame 0), then one NAV_WAYPOINT per point in frame 3.
std::string formatWaypointFile(const std::vector<Point2>& worldPath, const GeoDatum& datum);

// The same, written atomically (planner/map/atomic_file.h); InputError naming `path` on failure.
void writeQgcPlan(const std::string& path, const std::vector<Point2>& worldPath,
                  const GeoDatum& datum, Autopilot autopilot);
void writeWaypointFile(const std::string& path, const std::vector<Point2>& worldPath,
                       const GeoDatum& datum);

// A mission file read back.
struct MissionFile {
  MissionFileKind kind = MissionFileKind::QgcPlan;
  std::vector<GeoPoint> waypoints;  // the NAV_WAYPOINT items' latitude / longitude, as written
  std::vector<Point2> worldPath;    // the same points in map metres, through the datum
  // mission.plannedHomePosition, or the WPL home line (index 0); not a path point.
  std::optional<GeoPoint> home;
  // One line per item (or section) left out, naming it: every command but NAV_WAYPOINT is skipped
  // ("mission.items[2]: DO_CHANGE_SPEED (178) skipped: ..."), and so are a plan's geofence and
  // rally points.
  std::vector<std::string> skipped;
};

// Reads either kind: by the extension (.plan, .waypoints), else by the content (a JSON object is
// a plan). Lenient in layout (a WPL line may separate its fields by tabs, spaces or commas; blank
// and '#' lines are skipped), strict in content: a file that does not say exactly which path it
// holds is an InputError with one line naming the file, the line (WPL) or the JSON key, and the
// problem. A ComplexItem (survey, corridor scan, ...) is refused: it stands for waypoints that
// only QGroundControl computes. `datum` places the latitudes / longitudes on the map: without one
// the file is still checked, then refused (saying that a datum is needed).
MissionFile parseMissionFile(const std::string& text, const std::string& fileName,
                             const std::optional<GeoDatum>& datum);
MissionFile readMissionFile(const std::string& path, const std::optional<GeoDatum>& datum);

// A mission file is at most this large (65535 items of a generously indented plan fit in it).
inline constexpr std::size_t kMaxMissionFileBytes = 64u << 20;

}  // namespace bd::mav
