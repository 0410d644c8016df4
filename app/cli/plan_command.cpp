// SPDX-License-Identifier: MIT
#include "app/cli/plan_command.h"

#include <QCommandLineParser>
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli/cli_common.h"
#include "app/cli/commands.h"
#include "planner/core/geo_datum.h"
#include "planner/core/input_error.h"
#include "planner/core/robot_footprint.h"
#include "planner/bulldozer/bulldozer_planner.h"
#include "planner/link/autopilot.h"
#include "planner/link/plan_files.h"
#include "planner/registry/parameter_checks.h"
#include "planner/paths/path_metrics.h"
#include "planner/registry/planner_registry.h"
#include "planner/tracking/robot_profile.h"

namespace bd::cli {

namespace {

// The options every planner gets; its own parameters are added from its table.
const char* const kFixedOptions[] = {"map",     "start",  "goal",     "planner", "world",
                                     "out",     "report", "timeout",  "help",    "h",
                                     "profile", "datum",  "autopilot"};

std::string joinedProfileNames() {
  std::string list;
  for (const auto& n : robotProfileNames())
    list += (list.empty() ? "" : ", ") + n;
  return list;
}

// The path's clearance against the obstacles' squares (the map as it is): the least, where, and
// whether it keeps the robot's radius plus the clearance asked for.
nlohmann::ordered_json clearanceJson(const OccupancyGrid& grid, const PathMetrics& metrics,
                                     double radiusM, double clearanceM, bool havePath);

std::string joinedPlannerNames() {
  std::string list;
  for (const auto& n : plannerNames())
    list += (list.empty() ? "" : ", ") + n;
  return list;
}

// The planner named by --planner NAME / --planner=NAME, read before the full parse (its options
// depend on it); empty when not given.
QString prescanPlanner(const QStringList& arguments) {
  for (int i = 1; i < arguments.size(); ++i) {
    const QString& a = arguments[i];
    if ((a == "--planner" || a == "-planner") && i + 1 < arguments.size())
      return arguments[i + 1];
    if (a.startsWith("--planner="))
      return a.mid(10);
  }
  return {};
}

QString describe(const ParameterSpec& spec) {
  using T = ParameterSpec::Type;
  QString text = QString::fromStdString(spec.description);
  switch (spec.type) {
    case T::Choice: {
      QStringList c;
      for (const auto& s : spec.choices)
        c << QString::fromStdString(s);
      text += " [" + c.join('|') + "]";
      break;
    }
    case T::Bool:
      text += " [true|false]";
      break;
    case T::Int:
    case T::Double:
      text += QString(" [%1..%2]").arg(spec.minimum, 0, 'g', 16).arg(spec.maximum, 0, 'g', 16);
      break;
  }
  return text + " (default " + QString::fromStdString(spec.defaultValue) + ")";
}

QString valueName(const ParameterSpec& spec) {
  using T = ParameterSpec::Type;
  switch (spec.type) {
    case T::Int:
      return "N";
    case T::Double:
      return "X";
    case T::Bool:
      return "BOOL";
    case T::Choice:
      return "NAME";
  }
  return "VALUE";
}

std::string formatCoordinate(double v) {
  char text[48];
  std::snprintf(text, sizeof text, "%.6f", v);
  std::string s = text;
  if (s == "-0.000000")
    s = "0.000000";  // one spelling for zero, whatever the rounding
  return s;
}

std::vector<Point2> worldPathOf(const Path& path, const OccupancyGrid& grid) {
  std::vector<Point2> world;
  world.reserve(path.size());
  for (const Point2& p : path)
    world.push_back(grid.toWorld(p));
  return world;
}

std::string pathCsv(const Path& path, const OccupancyGrid& grid, bool world) {
  std::string out = "x,y\n";
  for (const Point2& p : path) {
    const Point2 q = world ? grid.toWorld(p) : p;
    out += formatCoordinate(q.x) + "," + formatCoordinate(q.y) + "\n";
  }
  return out;
}

nlohmann::ordered_json pointJson(const OccupancyGrid& grid, Point2 p) {
  const Point2 w = grid.toWorld(p);
  nlohmann::ordered_json j;
  j["x"] = p.x;
  j["y"] = p.y;
  j["world"] = {{"x", w.x}, {"y", w.y}};
  return j;
}

double number(double v) {
  return std::isfinite(v) ? v : -1.0;
}

nlohmann::ordered_json clearanceJson(const OccupancyGrid& grid, const PathMetrics& metrics,
                                     double radiusM, double clearanceM, bool havePath) {
  nlohmann::ordered_json j;
  j["wanted_m"] = radiusM + clearanceM;  // the robot's radius plus the clearance asked for
  if (!havePath)
    return j;
  j["min_m"] = number(metrics.minClearanceM);
  j["min_px"] = number(metrics.minClearancePx);
  j["at"] = pointJson(grid, metrics.minClearanceAt);
  j["keeps_radius"] = metrics.minClearanceM >= radiusM - 1e-9;
  j["met"] = metrics.minClearanceM >= radiusM + clearanceM - 1e-9;
  return j;
}

}  // namespace

int runPlanCommand(const QStringList& arguments) {
  QString plannerName = prescanPlanner(arguments);
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Plans a path from start to goal on a map and writes it as CSV (header x,y; one waypoint per "
      "line, pixel units, or metres with --world), or as a mission file QGroundControl and Mission "
      "Planner open (--out x.plan, --out x.waypoints: latitude / longitude through --datum), with "
      "an optional JSON report. Exit code 0: path "
      "found; 2: the planner found no path (stderr says why); 1: invalid input.\n"
      "Planners: " +
      QString::fromStdString(joinedPlannerNames()) +
      ". The options after --timeout are the chosen planner's parameters (see --planner NAME "
      "--help).");
  parser.addHelpOption();
  parser.addOptions({
      {"map", "The map or scenario file (ROS YAML, scenario, image, Moving AI .map).", "FILE"},
      {"start", "Start X,Y in pixels (metres with --world); default: the map's start.", "X,Y"},
      {"goal", "Goal X,Y in pixels (metres with --world); default: the map's goal.", "X,Y"},
      {"planner",
       "The planner: " + QString::fromStdString(joinedPlannerNames()) +
           " (default: the scenario's, else bulldozer).",
       "NAME"},
      {"world", "Coordinates in metres in the map's frame (--start, --goal and path.csv)."},
      {"out",
       "Write the path: CSV; by the extension .plan a QGroundControl plan, .waypoints a QGC WPL "
       "110 mission (Mission Planner), both in latitude / longitude through --datum.",
       "path.csv"},
      {"datum",
       "The map's geodetic datum, for a .plan or .waypoints --out: the WGS-84 latitude and "
       "longitude (degrees) of the map frame's origin and the compass heading of its +y axis "
       "(degrees clockwise from north, default 0).",
       "LAT,LON[,HEADING]"},
      {"autopilot",
       "The vehicle's autopilot a .plan names (its firmwareType): ardupilot, px4 or generic "
       "(default generic).",
       "NAME"},
      {"report", "Write a JSON report.", "report.json"},
      {"timeout", "Give up after this many seconds (status Timeout).", "SECONDS"},
      {"profile",
       "The robot: " + QString::fromStdString(joinedProfileNames()) +
           " (its radius and clearance; --robot-radius and --clearance override them). Default: "
           "a point robot, as in the paper.",
       "NAME"},
  });

  // The planner's parameters become options. A scenario may name the planner, so when --planner
  // is not given the parameters of the default (bulldozer) are offered and the scenario's planner
  // is checked after loading.
  const std::string prescanned =
      plannerName.isEmpty() ? plannerNames().front() : plannerName.toStdString();
  std::unique_ptr<Planner> planner = makePlanner(prescanned);
  if (!planner)
    throw InputError("--planner: unknown planner '" + prescanned + "' (one of " +
                     joinedPlannerNames() + ")");
  ParameterSpecs specs = planner->parameters();
  for (const auto& spec : specs) {
    bool clashes = false;
    for (const char* fixed : kFixedOptions)
      clashes = clashes || spec.name == fixed;
    if (clashes)
      continue;
    parser.addOption({QString::fromStdString(spec.name), describe(spec), valueName(spec)});
  }

  if (!parser.parse(arguments))
    throw InputError(parser.errorText().toStdString());
  if (parser.isSet("help")) {
    printCommandHelp(parser, "bulldozer plan --map FILE [options]");
    return kOk;
  }
  if (!parser.positionalArguments().isEmpty())
    throw InputError("unexpected argument '" + parser.positionalArguments().first().toStdString() +
                     "'");
  if (!parser.isSet("map"))
    throw InputError("--map FILE is required (see --help)");

  const LoadedMap loaded = loadMapForCli(parser.value("map"));
  if (plannerName.isEmpty() && !loaded.planner.empty() && loaded.planner != planner->name()) {
    planner = makePlanner(loaded.planner);
    if (!planner)
      throw InputError(loaded.path + ": unknown planner '" + loaded.planner + "' (one of " +
                       joinedPlannerNames() + ")");
    specs = planner->parameters();
  }
  const bool world = parser.isSet("world");

  // The output: a path CSV, or a mission file in latitude / longitude through the datum.
  const std::string out = parser.value("out").toStdString();
  const std::optional<mav::MissionFileKind> missionFile = mav::missionFileKindOf(out);  // none: ""
  std::optional<GeoDatum> datum = loaded.grid.datum();  // the map's own, if it has one
  if (parser.isSet("datum"))
    datum = parseDatum(parser.value("datum").toStdString(), "--datum");
  if (missionFile && !datum)
    throw InputError("--out " + out + ": a " + mav::missionFileKindName(*missionFile) +
                     " is in latitude / longitude and needs the map's geodetic datum (the map has "
                     "none: give --datum LAT,LON[,HEADING])");
  mav::Autopilot autopilot = mav::Autopilot::Generic;
  if (parser.isSet("autopilot")) {
    const auto named = mav::parseAutopilot(parser.value("autopilot").toStdString());
    if (!named)
      throw InputError("--autopilot: unknown autopilot '" +
                       parser.value("autopilot").toStdString() + "' (ardupilot, px4 or generic)");
    autopilot = *named;
  }

  const StartGoal sg = resolveStartGoal(loaded, parser.value("start"), parser.value("goal"), world);

  // A scenario's own parameters are checked against its own planner first, so that a bad value
  // names the file rather than an option.
  if (loaded.format == MapFormat::Scenario) {
    const std::string own = loaded.planner.empty() ? plannerNames().front() : loaded.planner;
    if (auto problem = checkPlannerParameters(own, loaded.parameters, loaded.grid))
      throw InputError(loaded.path + ": parameters: " + *problem);
  }
  // Parameters: the scenario's, then the robot's, then the command line's.
  ParameterSet parameters;
  for (const auto& [name, value] : loaded.parameters.values())
    if (findSpec(specs, name))
      parameters.set(name, value);
  std::string profileName = "point";
  if (parser.isSet("profile")) {
    profileName = parser.value("profile").toStdString();
    const auto profile = findRobotProfile(profileName);
    if (!profile)
      throw InputError("--profile: unknown profile '" + profileName +
                       "' (known: " + joinedProfileNames() + ")");
    applyRobot(*profile, specs, parameters);
  }
  for (const auto& spec : specs) {
    const QString option = QString::fromStdString(spec.name);
    if (parser.optionNames().contains(option))
      parameters.set(spec.name, parser.value(option).trimmed().toStdString());
  }
  if (auto problem = validate(specs, parameters))
    throw InputError("--" + *problem);
  if (auto problem = checkPlannerParameters(planner->name(), parameters, loaded.grid))
    throw InputError("--" + *problem);

  StopCondition stop;
  if (parser.isSet("timeout")) {
    bool ok = false;
    const double seconds = parser.value("timeout").toDouble(&ok);
    if (!ok || !std::isfinite(seconds) || seconds <= 0)
      throw InputError("--timeout: '" + parser.value("timeout").toStdString() +
                       "' is not a positive number of seconds");
    stop = StopCondition::withTimeout(std::chrono::duration<double>(seconds));
  }

  auto map = std::make_shared<const OccupancyGrid>(loaded.grid);
  const Result result = planner->solve({map, sg.start, sg.goal, parameters}, stop);
  if (result.status == PlanStatus::InvalidParameters)
    throw InputError(result.message);

  // The report.
  nlohmann::ordered_json report;
  report["status"] = toString(result.status);
  report["message"] = result.message;
  report["planner"] = planner->name();
  report["map"] = loaded.path;
  report["start"] = pointJson(loaded.grid, sg.start);
  report["goal"] = pointJson(loaded.grid, sg.goal);
  nlohmann::ordered_json params = nlohmann::ordered_json::object();
  for (const auto& spec : specs)
    params[spec.name] = parameters.raw(spec.name).value_or(spec.defaultValue);
  report["parameters"] = params;
  const PathMetrics metrics = computePathMetrics(loaded.grid, result.path);
  const RobotFootprint footprint = robotFootprint(parameters);
  const double radiusM = footprint.radius, clearanceM = footprint.clearance;
  const bool custom =
      parser.optionNames().contains("robot-radius") || parser.optionNames().contains("clearance");
  report["robot"] = {{"profile", custom ? profileName + " (custom)" : profileName},
                     {"radius_m", radiusM},
                     {"clearance_m", clearanceM}};
  report["clearance"] = clearanceJson(loaded.grid, metrics, radiusM, clearanceM, result.ok());
  if (result.narrowest) {
    report["narrowest_passage"] = {
        {"at", pointJson(loaded.grid, result.narrowest->where)},
        {"width_px", result.narrowest->widthPx},
        {"width_m", result.narrowest->widthPx * loaded.grid.resolution()}};
  }
  report["length_px"] = metrics.lengthPx;
  report["length_m"] = metrics.lengthM;
  nlohmann::ordered_json times;
  times["total"] = result.totalMs;
  for (const std::string& phase : bulldozerStageNames())  // the same keys for every planner
    times[phase] = 0.0;
  for (const auto& t : result.timings)
    times[t.phase] = t.ms;
  report["time_ms"] = times;
  auto fill = result.diagnostics.find("fill_iterations");
  report["fill_iterations"] = fill == result.diagnostics.end() ? 0 : fill->second;
  report["metrics"] = {{"waypoints", result.path.size()},
                       {"length_px", metrics.lengthPx},
                       {"length_m", metrics.lengthM},
                       {"min_clearance_px", number(metrics.minClearancePx)},
                       {"min_clearance_m", number(metrics.minClearanceM)},
                       {"turns", metrics.turns},
                       {"total_turning_rad", metrics.totalTurningRad}};
  nlohmann::ordered_json diagnostics = nlohmann::ordered_json::object();
  for (const auto& [k, v] : result.diagnostics)
    diagnostics[k] = v;
  report["diagnostics"] = diagnostics;
  nlohmann::ordered_json keyPoints = nlohmann::ordered_json::array();
  for (const Point2& k : result.keyPoints)
    keyPoints.push_back({k.x, k.y});
  report["key_points"] = keyPoints;
  if (result.trap)
    report["trap"] = pointJson(loaded.grid, *result.trap);

  if (parser.isSet("report"))
    writeTextFileAtomically(parser.value("report").toStdString(), report.dump(2) + "\n");
  if (!result.ok()) {
    std::fprintf(stderr, "bulldozer plan: %s: %s\n", toString(result.status),
                 result.message.c_str());
    return kPlannerFailed;
  }
  if (missionFile) {
    const std::vector<Point2> worldPath = worldPathOf(result.path, loaded.grid);
    if (*missionFile == mav::MissionFileKind::QgcPlan)
      mav::writeQgcPlan(out, worldPath, *datum, autopilot);
    else
      mav::writeWaypointFile(out, worldPath, *datum);
  } else if (parser.isSet("out"))
    writeTextFileAtomically(out, pathCsv(result.path, loaded.grid, world));
  std::printf("%s: %s, %zu waypoints, %.2f px (%.3f m), %.3f ms\n", planner->name().c_str(),
              toString(result.status), result.path.size(), metrics.lengthPx, metrics.lengthM,
              result.totalMs);
  if (radiusM + clearanceM > 0.0)
    std::printf(
        "clearance: min %.3f m at (%.1f, %.1f) px; wanted %.3f m (radius %.3f + %.3f): %s\n",
        metrics.minClearanceM, metrics.minClearanceAt.x, metrics.minClearanceAt.y,
        radiusM + clearanceM, radiusM, clearanceM,
        metrics.minClearanceM >= radiusM + clearanceM - 1e-9 ? "met" : "not met");
  return kOk;
}

}  // namespace bd::cli
