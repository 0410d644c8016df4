// SPDX-License-Identifier: MIT
#include "app/cli/send_command.h"

#include <QCommandLineParser>
#include <QEventLoop>
#include <QFileInfo>
#include <QTimer>
#include <cstdio>
#include <limits>

#include "app/cli/cli_common.h"
#include "app/cli/commands.h"
#include "app/cli/upload_progress.h"
#include "planner/core/input_error.h"
#include "planner/link/command_client.h"
#include "planner/link/mission_items.h"
#include "planner/link/mission_uploader.h"
#include "planner/tracking/path_csv.h"
#include "transport/link_session.h"

namespace bd::cli {
namespace {

struct SendOptions {
  LinkConfig link;
  std::vector<mav::MissionItemInt> mission;
  mav::UploadOptions upload;
  double waitVehicleSeconds = 5;
  bool start = false;
};

long parseInteger(const QCommandLineParser& args, const QString& option, long min, long max) {
  bool ok = false;
  const long value = args.value(option).toLong(&ok);
  if (!ok || value < min || value > max)
    throw InputError(QString("--%1: '%2' is not a whole number in [%3, %4]")
                         .arg(option, args.value(option))
                         .arg(min)
                         .arg(max)
                         .toStdString());
  return value;
}

LinkConfig parseLink(const QCommandLineParser& args) {
  if (int(args.isSet("port")) + int(args.isSet("udp")) + int(args.isSet("tcp")) != 1)
    throw InputError("give exactly one of --port DEVICE, --udp HOST:PORT and --tcp HOST:PORT");
  LinkConfig link;
  if (args.isSet("port")) {
    link.kind = LinkConfig::Kind::Serial;
    link.device = args.value("port");
    if (!QFileInfo::exists(link.device))
      throw InputError("--port: " + link.device.toStdString() + " does not exist");
    link.baud = static_cast<int>(parseInteger(args, "baud", 50, 4000000));
    return link;
  }
  const QString option = args.isSet("udp") ? QStringLiteral("udp") : QStringLiteral("tcp");
  const QString text = args.value(option);
  const std::optional<HostPort> address = parseHostPort(text);
  if (!address)
    throw InputError("--" + option.toStdString() + ": '" + text.toStdString() +
                     "' is not HOST:PORT");
  link.kind = args.isSet("udp") ? LinkConfig::Kind::Udp : LinkConfig::Kind::Tcp;
  link.host = address->host;
  link.port = address->port;
  return link;
}

std::vector<mav::MissionItemInt> readMission(const QCommandLineParser& args) {
  if (!args.isSet("path"))
    throw InputError("--path is required");
  const bool world = args.isSet("world");
  if (!world && !args.isSet("map"))
    throw InputError(
        "--path is in pixel units: give --map to convert it, or --world if it is "
        "already in metres in the map's frame");
  const std::string file = args.value("path").toStdString();
  const Path path = readPathCsv(file);
  std::optional<LoadedMap> map;
  if (args.isSet("map"))
    map = loadMapForCli(args.value("map"));
  for (std::size_t i = 0; map && i < path.size(); ++i) {
    const Point2 pixel = world ? map->grid.toPixel(path[i]) : path[i];
    if (!map->grid.contains(pixel))
      throw InputError(file + ": waypoint " + std::to_string(i + 1) + " (" +
                       std::to_string(path[i].x) + ", " + std::to_string(path[i].y) +
                       ") is outside the map " + map->path);
  }
  // The target ids are the uploader's (the vehicle heard from); 1/1 until then.
  return world ? mav::missionFromWorldPath(path, 1, 1)
               : mav::missionFromPixelPath(map->grid, path, 1, 1);
}

SendOptions parseOptions(const QCommandLineParser& args) {
  SendOptions o;
  o.link = parseLink(args);
  o.mission = readMission(args);
  o.upload.handshakeTimeout = parseInteger(args, "handshake-timeout", 1, 600000);
  o.upload.itemTimeout = parseInteger(args, "item-timeout", 1, 600000);
  o.upload.maxRetries = static_cast<int>(parseInteger(args, "retries", 0, 1000));
  bool ok = false;
  o.waitVehicleSeconds = args.value("wait-vehicle").toDouble(&ok);
  if (!ok || o.waitVehicleSeconds < 0 || o.waitVehicleSeconds > 3600)
    throw InputError("--wait-vehicle: '" + args.value("wait-vehicle").toStdString() +
                     "' is not a number of seconds in [0, 3600]");
  o.start = args.isSet("start");
  return o;
}

struct Outcome {
  int code = -1;
  QString line;
};

// Connects, waits for the vehicle, uploads, optionally starts; the first failure ends it.
Outcome runUpload(const SendOptions& o) {
  LinkSession session;
  session.setUploadOptions(o.upload);
  UploadProgress progress(stderr);
  QEventLoop loop;
  Outcome outcome;
  bool uploadStarted = false;
  const auto finish = [&](int code, const QString& line) {
    if (outcome.code >= 0)
      return;
    outcome = {code, line};
    loop.quit();
  };
  const auto startUpload = [&] {
    if (uploadStarted)
      return;
    uploadStarted = true;
    session.sendMission(o.mission);
  };
  QObject::connect(&session, &LinkSession::stateChanged, [&](LinkState state, const QString& why) {
    if (state == LinkState::Online)
      startUpload();
    else if (state == LinkState::Disconnected && outcome.code < 0)
      // "cannot open tcp 127.0.0.1:5760: connection refused": the link named once.
      finish(kPlannerFailed,
             "cannot open " +
                 (why.startsWith(describe(o.link) + ": ") ? why : describe(o.link) + ": " + why));
    else if (state == LinkState::Lost && !uploadStarted)
      finish(kPlannerFailed, "link lost: " + why);
  });
  QObject::connect(&session, &LinkSession::uploadProgress,
                   [&](int acknowledged, int total) { progress.update(acknowledged, total); });
  QObject::connect(&session, &LinkSession::uploadFinished, [&](bool ok, const QString& message) {
    progress.finish();
    if (!ok)
      finish(kPlannerFailed, "upload failed: " + message);
    else if (o.start)
      session.startMission();
    else
      finish(kOk, message);
  });
  QObject::connect(&session, &LinkSession::commandFinished,
                   [&](int command, int result, const QString& message) {
                     if (command != mav::MAV_CMD_MISSION_START)
                       return;
                     if (result == mav::MAV_RESULT_ACCEPTED)
                       finish(kOk,
                              QStringLiteral("accepted by the vehicle: %1 items; mission started")
                                  .arg(o.mission.size()));
                     else
                       finish(kPlannerFailed, "start failed: " + message);
                   });
  QTimer vehicleWait;
  vehicleWait.setSingleShot(true);
  QObject::connect(&vehicleWait, &QTimer::timeout, [&] {
    if (!uploadStarted)
      finish(kPlannerFailed, QStringLiteral("no vehicle heartbeat within %1 s on %2")
                                 .arg(o.waitVehicleSeconds)
                                 .arg(describe(o.link)));
  });

  session.connectLink(o.link);
  if (outcome.code < 0) {
    if (o.waitVehicleSeconds == 0)
      startUpload();  // do not wait: the handshake's timeout decides
    else
      vehicleWait.start(static_cast<int>(o.waitVehicleSeconds * 1000));
    loop.exec();
  }
  session.disconnectLink();
  return outcome;
}

}  // namespace

int runSend(const QStringList& arguments) {
  QCommandLineParser args;
  args.setApplicationDescription(
      "Uploads a path to a robot as a MAVLink 2 mission (MISSION_ITEM_INT waypoints in "
      "MAV_FRAME_LOCAL_NED) over a serial port, UDP or TCP. Exit code 0 only when the vehicle "
      "accepted "
      "the whole mission (and, with --start, the start command); 2 when the upload failed (one "
      "line says why); 1 for bad input.");
  args.addHelpOption();
  args.addOptions({
      {"port", "Serial device of the telemetry link, e.g. /dev/ttyUSB0.", "DEVICE"},
      {"baud", "Baud rate of the serial link, 8N1 (default 115200).", "B", "115200"},
      {"udp", "Listen on HOST:PORT for the vehicle (MAVLink's usual 127.0.0.1:14550).",
       "HOST:PORT"},
      {"tcp",
       "Connect to the vehicle listening on TCP HOST:PORT (ArduPilot SITL: 127.0.0.1:5760; "
       "bulldozer-robot-sim --tcp-listen).",
       "HOST:PORT"},
      {"path", "The path: CSV with header x,y in pixel units (metres with --world).", "CSV"},
      {"map", "Map or scenario file; converts a pixel path into the map's metric frame.", "FILE"},
      {"world", "The path is already in metres in the map's frame."},
      {"start", "Start the mission (MAV_CMD_MISSION_START) once it is accepted."},
      {"handshake-timeout", "MISSION_COUNT -> first request timeout, ms (default 1500).", "MS",
       "1500"},
      {"item-timeout", "Item -> next request timeout, ms (default 250).", "MS", "250"},
      {"retries", "Resends of one message before the upload fails (default 5).", "N", "5"},
      {"wait-vehicle",
       "Wait this long for the vehicle's heartbeat before uploading (default 5; 0: "
       "upload at once).",
       "SEC", "5"},
  });
  if (!args.parse(arguments))
    throw InputError(args.errorText().toStdString());
  if (args.isSet("help")) {
    printCommandHelp(args,
                     "bulldozer send --port DEVICE [--baud B] | --udp HOST:PORT | --tcp HOST:PORT "
                     "--path CSV [--map FILE] [--world] [--start] [options]");
    return kOk;
  }
  if (!args.positionalArguments().isEmpty())
    throw InputError("unexpected argument '" + args.positionalArguments().first().toStdString() +
                     "'");
  const SendOptions options = parseOptions(args);
  const Outcome outcome = runUpload(options);
  if (outcome.code == kOk)
    std::printf("%s\n", qPrintable(outcome.line));
  else
    std::fprintf(stderr, "bulldozer send: %s\n", qPrintable(outcome.line));
  return outcome.code;
}

}  // namespace bd::cli
