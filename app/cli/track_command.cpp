// SPDX-License-Identifier: MIT
#include "app/cli/track_command.h"

#include <QCommandLineParser>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <vector>

#include "app/cli/cli_common.h"
#include "app/cli/commands.h"
#include "planner/core/input_error.h"
#include "planner/registry/planner_registry.h"
#include "planner/tracking/path_csv.h"
#include "planner/tracking/track_path.h"

namespace bd::cli {

namespace {

std::vector<double> parseNumbers(const QString& text, const QString& option, int count) {
  const QStringList parts = text.split(',');
  std::vector<double> values;
  bool ok = parts.size() == count;
  for (const QString& part : parts) {
    bool good = false;
    const double v = part.trimmed().toDouble(&good);
    ok = ok && good && std::isfinite(v);
    values.push_back(v);
  }
  if (!ok)
    throw InputError(QString("--%1: '%2' is not %3 comma-separated numbers")
                         .arg(option, text)
                         .arg(count)
                         .toStdString());
  return values;
}

double parseNumber(const QString& text, const QString& option) {
  return parseNumbers(text, option, 1).front();
}

QString profileList() {
  QStringList names;
  for (const auto& n : robotProfileNames())
    names << QString::fromStdString(n);
  return names.join(", ");
}

// nullopt when the planner found no path (it has said why on stderr).
std::optional<Path> planPath(const LoadedMap& map, const QCommandLineParser& args, bool world,
                             const RobotProfile& robot) {
  // A scenario file may name its planner and parameters; --planner overrides both.
  const bool fromMap = !args.isSet("planner") && !map.planner.empty();
  const QString plannerName = fromMap ? QString::fromStdString(map.planner) : args.value("planner");
  std::unique_ptr<Planner> planner = makePlanner(plannerName.toStdString());
  if (!planner)
    throw InputError(QString("--path is required: planner '%1' is not available in this build")
                         .arg(plannerName)
                         .toStdString());
  const StartGoal sg = resolveStartGoal(map, args.value("start"), args.value("goal"), world);
  Problem problem;
  problem.map = std::make_shared<const OccupancyGrid>(map.grid);
  problem.start = sg.start;
  problem.goal = sg.goal;
  if (fromMap || map.planner.empty() || map.planner == plannerName.toStdString())
    problem.parameters = map.parameters;
  applyRobot(robot, planner->parameters(), problem.parameters);  // the robot that is tracked
  const Result result = planner->solve(problem, StopCondition::never());
  if (!result.ok()) {
    std::fprintf(stderr, "bulldozer track: %s found no path (%s): %s\n", qPrintable(plannerName),
                 toString(result.status), result.message.c_str());
    return std::nullopt;
  }
  return result.path;
}

void printTable(const TrackingRun& run) {
  const TrackingMetrics& m = run.result.metrics;
  std::printf("State   Max abs.    MAE         RMSE        Final\n");
  const auto row = [](const char* name, const ErrorStats& s, const char* unit) {
    std::printf("%-7s %-11.4g %-11.4g %-11.4g %-11.4g %s\n", name, s.maxAbs, s.mae, s.rmse, s.final,
                unit);
  };
  row("X", m.x, "m");
  row("Y", m.y, "m");
  row("Theta", m.theta, "rad");
  std::printf("Max position error %.4g m, max cross-track %.4g m, final %.4g m\n",
              m.maxPositionError, m.maxCrossTrack, m.finalPositionError);
  std::printf("Reference %.2f m in %.2f s; completion %.2f s%s\n", run.reference.length(),
              run.reference.duration(), m.completionTime,
              m.reachedGoal ? "" : " (did not come within the goal tolerance)");
}

}  // namespace

int runTrack(const QStringList& arguments) {
  QCommandLineParser args;
  args.setApplicationDescription(
      "Follows a path with a simulated differential-drive robot (Kanayama's controller, RK4) and "
      "reports the tracking errors in metres and radians.");
  args.addHelpOption();
  args.addOptions({
      {"map", "Map or scenario file (required).", "FILE"},
      {"path", "Path to follow: CSV with header x,y in pixel units (metres with --world).", "CSV"},
      {"planner", "Planner used when --path is not given.", "NAME", "bulldozer"},
      {"start", "Start for planning, X,Y (default: the map's).", "X,Y"},
      {"goal", "Goal for planning, X,Y (default: the map's).", "X,Y"},
      {"world", "--start, --goal and --path are in metres in the map's frame."},
      {"profile",
       "Robot profile: " + profileList() +
           ". Its limits drive the simulation; its radius and clearance also the planning.",
       "NAME", "p3dx"},
      {"robot-radius", "Override the profile's radius (m).", "M"},
      {"clearance", "Override the profile's clearance beyond the radius (m).", "M"},
      {"speed", "Desired speed v_d on straight stretches, m/s.", "V", "0.4"},
      {"gains", "Kanayama gains k1,k2,k3 (default 2,9,6).", "K1,K2,K3"},
      {"offset", "Initial pose offset dx,dy,dtheta (m, m, rad).", "DX,DY,DTH"},
      {"noise", "Process noise: std of v and w per step (m/s, rad/s).", "S", "0"},
      {"seed", "Seed of the process noise.", "N", "1"},
      {"dt", "Simulation step, s.", "DT", "0.01"},
      {"report", "Write the metrics as JSON.", "FILE"},
      {"log", "Write the per-step log as CSV.", "FILE"},
  });
  if (!args.parse(arguments))
    throw InputError(args.errorText().toStdString());
  if (args.isSet("help")) {
    printCommandHelp(args, "bulldozer track --map FILE [options]");
    return kOk;
  }
  if (!args.positionalArguments().isEmpty())
    throw InputError("unexpected argument '" + args.positionalArguments().first().toStdString() +
                     "'");
  if (!args.isSet("map"))
    throw InputError("--map is required");

  TrackingSetup setup;
  const std::string profileName = args.value("profile").toStdString();
  const auto profile = findRobotProfile(profileName);
  if (!profile)
    throw InputError("--profile: unknown profile '" + profileName +
                     "' (known: " + profileList().toStdString() + ")");
  setup.profile = *profile;
  if (args.isSet("robot-radius"))
    setup.profile.footprintRadius = parseNumber(args.value("robot-radius"), "robot-radius");
  if (args.isSet("clearance"))
    setup.profile.clearance = parseNumber(args.value("clearance"), "clearance");
  validate(setup.profile);
  setup.trajectory.desiredSpeed = parseNumber(args.value("speed"), "speed");
  if (setup.trajectory.desiredSpeed <= 0.0 ||
      setup.trajectory.desiredSpeed > setup.profile.maxLinearSpeed)
    throw InputError(QString("--speed: %1 is outside (0, %2] m/s for profile %3")
                         .arg(args.value("speed"))
                         .arg(setup.profile.maxLinearSpeed)
                         .arg(QString::fromStdString(profileName))
                         .toStdString());
  if (args.isSet("gains")) {
    const auto k = parseNumbers(args.value("gains"), "gains", 3);
    if (k[0] <= 0 || k[1] <= 0 || k[2] <= 0)
      throw InputError("--gains: every gain must be positive, got '" +
                       args.value("gains").toStdString() + "'");
    setup.gains = {k[0], k[1], k[2]};
  }
  if (args.isSet("offset")) {
    const auto o = parseNumbers(args.value("offset"), "offset", 3);
    setup.simulation.initialOffset = {o[0], o[1], o[2]};
  }
  setup.simulation.noiseStd = parseNumber(args.value("noise"), "noise");
  if (setup.simulation.noiseStd < 0)
    throw InputError("--noise: must be zero or positive, got " + args.value("noise").toStdString());
  bool seedOk = false;
  setup.simulation.seed = args.value("seed").toULongLong(&seedOk);
  if (!seedOk)
    throw InputError("--seed: '" + args.value("seed").toStdString() + "' is not a number");
  setup.simulation.dt = parseNumber(args.value("dt"), "dt");
  if (setup.simulation.dt <= 0 || setup.simulation.dt > 0.5)
    throw InputError("--dt: " + args.value("dt").toStdString() + " is outside (0, 0.5] s");

  const bool world = args.isSet("world");
  const LoadedMap map = loadMapForCli(args.value("map"));
  Path path;
  if (args.isSet("path")) {
    const std::string file = args.value("path").toStdString();
    path = readPathCsv(file);
    for (std::size_t i = 0; i < path.size(); ++i) {
      const Point2 given = path[i];
      if (world)
        path[i] = map.grid.toPixel(given);
      if (!map.grid.contains(path[i]))
        throw InputError(file + ": waypoint " + std::to_string(i + 1) + " (" +
                         std::to_string(given.x) + ", " + std::to_string(given.y) +
                         ") is outside the map " + map.path);
    }
  } else {
    const std::optional<Path> planned = planPath(map, args, world, setup.profile);
    if (!planned)
      return kPlannerFailed;
    path = *planned;
  }
  const TrackingRun run = trackPath(map.grid, path, setup);
  printTable(run);
  if (args.isSet("report"))
    writeTextFileAtomically(
        args.value("report").toStdString(),
        trackingReportJson(run.result.metrics, run.info, run.result.steps.size()));
  if (args.isSet("log"))
    writeTextFileAtomically(args.value("log").toStdString(), trackingLogCsv(run.result));
  return kOk;
}

}  // namespace bd::cli
