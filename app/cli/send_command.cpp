// SPDX-License-Identifier: MIT
#include "app/cli/send_command.h"

#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFileInfo>
#include <QTimer>
#include <cstdio>
#include <limits>

#include "app/cli/cli_common.h"
#include "app/cli/commands.h"
#include "app/cli/upload_progress.h"
#include "planner/core/geo_datum.h"
#include "planner/core/input_error.h"
#include "planner/link/mission_actions.h"
#include "planner/link/command_client.h"
#include "planner/link/mission_items.h"
#include "planner/link/mission_uploader.h"
#include "planner/link/plan_files.h"
#include "planner/tracking/path_csv.h"
#include "transport/link_session.h"
#include "transport/link_signing.h"

namespace bd::cli {
namespace {

struct SendOptions {
  LinkConfig link;
  PathUpload path;  // the world path, the datum, the frame override
  mav::UploadOptions upload;
  double waitVehicleSeconds = 5;
  bool start = false;
  std::optional<mav::SigningKey> signingKey;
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

// The path in the map frame (metres), checked against the map when one is given; the map's
// datum, if it has one.
PathUpload readPath(const QCommandLineParser& args) {
  if (!args.isSet("path"))
    throw InputError("--path is required");
  const bool world = args.isSet("world");
  const bool missionFile = mav::missionFileKindOf(args.value("path").toStdString()).has_value();
  if (!world && !missionFile && !args.isSet("map"))
    throw InputError(
        "--path is in pixel units: give --map to convert it, or --world if it is "
        "already in metres in the map's frame");
  const std::string file = args.value("path").toStdString();
  std::optional<LoadedMap> map;
  if (args.isSet("map"))
    map = loadMapForCli(args.value("map"));
  PathUpload upload;
  if (map)
    upload.datum = map->grid.datum();
  if (args.isSet("datum"))
    upload.datum = parseDatum(args.value("datum").toStdString(), "--datum");
  // A QGroundControl plan or a Mission Planner waypoint file: latitude / longitude, back to the
  // map frame through the datum.
  if (mav::missionFileKindOf(file)) {
    upload.worldPath = mav::readMissionFile(file, upload.datum).worldPath;
    return upload;
  }
  const Path path = readPathCsv(file);
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Point2 pixel = world ? map ? map->grid.toPixel(path[i]) : path[i] : path[i];
    if (map && !map->grid.contains(pixel))
      throw InputError(file + ": waypoint " + std::to_string(i + 1) + " (" +
                       std::to_string(path[i].x) + ", " + std::to_string(path[i].y) +
                       ") is outside the map " + map->path);
    upload.worldPath.push_back(world ? path[i] : map->grid.toWorld(path[i]));
  }
  // Fails early, before any link is opened: every point must fit the encoding.
  mav::MissionEncoding check;
  check.datum = upload.datum;
  check.frame = upload.datum ? mav::MissionFrame::Global : mav::MissionFrame::Local;
  mav::encodeMission(upload.worldPath, check);
  return upload;
}

std::optional<mav::MissionFrame> parseFrame(const QCommandLineParser& args) {
  if (!args.isSet("frame"))
    return std::nullopt;
  const QString frame = args.value("frame");
  if (frame == QLatin1String("global"))
    return mav::MissionFrame::Global;
  if (frame == QLatin1String("local"))
    return mav::MissionFrame::Local;
  throw InputError("--frame: '" + frame.toStdString() + "' is not global or local");
}

SendOptions parseOptions(const QCommandLineParser& args) {
  SendOptions o;
  o.link = parseLink(args);
  o.path = readPath(args);
  o.path.frame = parseFrame(args);
  if (o.path.frame == mav::MissionFrame::Global && !o.path.datum)
    throw InputError(
        "--frame global needs the map's geodetic datum: the map has none; give --datum "
        "LAT,LON[,HEADING]");
  o.upload.handshakeTimeout = parseInteger(args, "handshake-timeout", 1, 600000);
  o.upload.itemTimeout = parseInteger(args, "item-timeout", 1, 600000);
  o.upload.finalAckTimeout = std::min<mav::Millis>(o.upload.finalAckTimeout, o.upload.itemTimeout);
  o.upload.maxRetries = static_cast<int>(parseInteger(args, "retries", 0, 1000));
  bool ok = false;
  o.waitVehicleSeconds = args.value("wait-vehicle").toDouble(&ok);
  if (!ok || o.waitVehicleSeconds < 0 || o.waitVehicleSeconds > 3600)
    throw InputError("--wait-vehicle: '" + args.value("wait-vehicle").toStdString() +
                     "' is not a number of seconds in [0, 3600]");
  o.start = args.isSet("start");
  o.signingKey = readSigningOption(args.value("signing-key"), args.value("signing-passphrase-file"));
  return o;
}

struct Outcome {
  int code = -1;
  QString line;
};

// Why no vehicle HEARTBEAT was accepted, when the signing policy dropped what came: one clause,
// empty when nothing was dropped.
QString signingHint(const LinkStats& s, bool keyGiven) {
  if (keyGiven && s.badSignature + s.replayed + s.staleTimestamp > 0)
    return QStringLiteral(" (%1 frames signed with another key were dropped: the vehicle may use "
                          "another signing key)")
        .arg(s.badSignature + s.replayed + s.staleTimestamp);
  if (keyGiven && s.unsignedDropped > 0)
    return QStringLiteral(" (%1 unsigned frames were dropped: the vehicle does not sign; give it "
                          "the same key)")
        .arg(s.unsignedDropped);
  if (!keyGiven && s.signedDropped > 0)
    return QStringLiteral(" (%1 signed frames were dropped: the vehicle signs; give "
                          "--signing-key with its key)")
        .arg(s.signedDropped);
  return {};
}

// Connects, waits for the vehicle, uploads (and reads back), optionally starts; the first failure
// ends it. The vehicle's own texts (STATUSTEXT: "PreArm: ...") go to stderr as they come.
Outcome runUpload(const SendOptions& o) {
  LinkSession session;
  session.setUploadOptions(o.upload);
  if (o.signingKey)
    session.setSigning(o.signingKey, signingClockFile(QStringLiteral("bulldozer-send")));
  UploadProgress progress(stderr);
  QEventLoop loop;
  Outcome outcome;
  bool uploadStarted = false;
  QString accepted;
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
    session.sendPath(o.path);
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
  QObject::connect(&session, &LinkSession::statusText, [&](int, const QString& text) {
    progress.finish();
    std::fprintf(stderr, "vehicle: %s\n", qPrintable(text));
  });
  QObject::connect(&session, &LinkSession::uploadProgress,
                   [&](int acknowledged, int total) { progress.update(acknowledged, total); });
  QObject::connect(&session, &LinkSession::uploadFinished, [&](bool ok, const QString& message) {
    progress.finish();
    accepted = message;
    const QString autopilot = session.vehicle().autopilot;
    if (!ok && !o.path.datum && o.path.frame != mav::MissionFrame::Local &&
        (autopilot == QLatin1String("ardupilot") || autopilot == QLatin1String("px4")))
      finish(kInvalidInput,  // the input lacks what this vehicle needs: not a link failure
             QStringLiteral("the vehicle is %1, which takes latitude / longitude waypoints only: "
                            "give the map a datum or --datum LAT,LON[,HEADING]")
                 .arg(autopilot == QLatin1String("px4") ? QStringLiteral("PX4")
                                                        : QStringLiteral("ArduPilot")));
    else if (!ok)
      finish(kPlannerFailed, "upload failed: " + message);
    else if (o.start)
      session.startMission();
    else
      finish(kOk, message);
  });
  QObject::connect(&session, &LinkSession::actionFinished,
                   [&](int action, bool ok, const QString& message) {
                     if (action != static_cast<int>(mav::Action::Start))
                       return;
                     if (ok)
                       finish(kOk, accepted + "; mission started (" +
                                       message.section(QStringLiteral(": "), 1) + ")");
                     else
                       finish(kPlannerFailed, "start failed: " + message);
                   });
  QTimer vehicleWait;
  vehicleWait.setSingleShot(true);
  QObject::connect(&vehicleWait, &QTimer::timeout, [&] {
    if (!uploadStarted)
      finish(kPlannerFailed, QStringLiteral("no vehicle heartbeat %1within %2 s on %3%4")
                                 .arg(o.signingKey ? QStringLiteral("accepted ") : QString())
                                 .arg(o.waitVehicleSeconds)
                                 .arg(describe(o.link),
                                      signingHint(session.stats(), o.signingKey.has_value())));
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

// Connects, waits for the vehicle's heartbeat (unsigned, or signed with the old key), sends
// SETUP_SIGNING with the new key, then waits for a heartbeat signed with it: the proof that the
// vehicle took it.
Outcome runProvision(const LinkConfig& link, const std::optional<mav::SigningKey>& oldKey,
                     const mav::SigningKey& key, double waitSeconds) {
  LinkSession session;
  if (oldKey)
    session.setSigning(oldKey, signingClockFile(QStringLiteral("bulldozer-send")));
  QEventLoop loop;
  Outcome outcome;
  bool sent = false;
  const auto finish = [&](int code, const QString& line) {
    if (outcome.code >= 0)
      return;
    outcome = {code, line};
    loop.quit();
  };
  QElapsedTimer sinceSent;
  QObject::connect(&session, &LinkSession::stateChanged, [&](LinkState state, const QString& why) {
    if (state == LinkState::Online && !sent) {
      sent = session.provisionSigning(key, signingClockFile(QStringLiteral("bulldozer-send")));
      sinceSent.start();
    } else if (state == LinkState::Disconnected && outcome.code < 0) {
      finish(kPlannerFailed, "cannot open " + describe(link) + ": " + why);
    }
  });
  QTimer check;
  check.setInterval(100);
  QObject::connect(&check, &QTimer::timeout, [&] {
    // A heartbeat that arrived after the key went out: from then on only frames signed with the
    // new key verify, so it was signed with it.
    const double age = session.stats().heartbeatAge;
    if (sent && age >= 0 && age < sinceSent.elapsed() / 1000.0 - 0.05)
      finish(kOk, QStringLiteral("the vehicle signs with the new key: use --signing-key with it "
                                 "from now on"));
  });
  QTimer deadline;
  deadline.setSingleShot(true);
  QObject::connect(&deadline, &QTimer::timeout, [&] {
    finish(kPlannerFailed,
           sent ? QStringLiteral("the key was sent, but no heartbeat signed with it came within "
                                 "%1 s: the vehicle may not take SETUP_SIGNING on this link")
                      .arg(waitSeconds)
                : QStringLiteral("no vehicle heartbeat within %1 s on %2")
                      .arg(waitSeconds)
                      .arg(describe(link)));
  });
  session.connectLink(link);
  if (outcome.code < 0) {
    deadline.start(static_cast<int>(waitSeconds * 1000));
    check.start();
    loop.exec();
  }
  session.disconnectLink();
  return outcome;
}

}  // namespace

int runKeyProvision(const QStringList& arguments) {
  QCommandLineParser args;
  args.setApplicationDescription(
      "Gives the vehicle a MAVLink 2 signing key (SETUP_SIGNING) and checks that it then signs "
      "with it. The key travels in clear text: do it only over a link you trust, a USB cable to "
      "the robot, and say so with --yes. Exit 0 when a heartbeat signed with the new key arrived; "
      "2 when not; 1 for bad input.");
  args.addHelpOption();
  args.addPositionalArgument("provision", "Send the key to the vehicle.");
  args.addOptions({
      {"port", "Serial device of the link, e.g. /dev/ttyACM0 (the robot's USB port).", "DEVICE"},
      {"baud", "Baud rate of the serial link (default 115200).", "B", "115200"},
      {"udp", "Listen on HOST:PORT for the vehicle.", "HOST:PORT"},
      {"tcp", "Connect to the vehicle at HOST:PORT.", "HOST:PORT"},
      {"signing-key", "The key file to give the vehicle (bulldozer key new FILE).", "FILE"},
      {"old-signing-key", "The key the vehicle signs with now, if any.", "FILE"},
      {"yes", "The link is trusted: send the key in clear text over it."},
      {"wait-vehicle", "Seconds to wait for the vehicle and its answer (default 10).", "SEC",
       "10"},
  });
  if (!args.parse(arguments))
    throw InputError(args.errorText().toStdString());
  if (args.isSet("help")) {
    printCommandHelp(args, "bulldozer key provision --port DEVICE | --udp HOST:PORT | --tcp "
                           "HOST:PORT --signing-key FILE --yes");
    return kOk;
  }
  if (!args.isSet("signing-key"))
    throw InputError("--signing-key FILE is required (bulldozer key new FILE makes one)");
  const LinkConfig link = parseLink(args);
  const std::optional<mav::SigningKey> key = readSigningOption(args.value("signing-key"), {});
  const std::optional<mav::SigningKey> oldKey =
      readSigningOption(args.value("old-signing-key"), {});
  if (!args.isSet("yes"))
    throw InputError(
        "SETUP_SIGNING sends the secret key in clear text over the link: do it only over a cable "
        "you trust (USB), and confirm with --yes");
  bool ok = false;
  const double wait = args.value("wait-vehicle").toDouble(&ok);
  if (!ok || wait <= 0 || wait > 3600)
    throw InputError("--wait-vehicle: '" + args.value("wait-vehicle").toStdString() +
                     "' is not a number of seconds in (0, 3600]");
  const Outcome outcome = runProvision(link, oldKey, *key, wait);
  if (outcome.code == kOk)
    std::printf("%s\n", qPrintable(outcome.line));
  else
    std::fprintf(stderr, "bulldozer key provision: %s\n", qPrintable(outcome.line));
  return outcome.code;
}

int runSend(const QStringList& arguments) {
  QCommandLineParser args;
  args.setApplicationDescription(
      "Uploads a path to a robot as a MAVLink 2 mission over a serial port, UDP or TCP, in the frame "
      "its autopilot takes (ArduPilot and PX4: global waypoints through the map's geodetic "
      "datum, ArduPilot's home at seq 0; others: MAV_FRAME_LOCAL_NED), reads it back and "
      "compares. Exit code 0 only when the vehicle holds the whole mission exact (and, with "
      "--start, its heartbeat shows it armed and driving the mission); 2 when that failed (one "
      "line says why; the vehicle's own texts go to stderr as 'vehicle: ...'); 1 for bad input.");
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
      {"path",
       "The path: CSV with header x,y in pixel units (metres with --world), or a QGroundControl "
       ".plan / Mission Planner .waypoints file (latitude / longitude, through the datum).",
       "FILE"},
      {"map", "Map or scenario file; converts a pixel path into the map's metric frame.", "FILE"},
      {"world", "The path is already in metres in the map's frame."},
      {"start",
       "Start the mission once it is accepted: ArduPilot AUTO and arm, PX4 MISSION_START, "
       "others MISSION_START; done when the vehicle's heartbeat shows it."},
      {"datum",
       "The map frame's origin on the Earth, degrees: latitude, longitude and the heading of the "
       "map's +y axis from true north (default 0); overrides the map's own datum.",
       "LAT,LON[,HEADING]"},
      {"frame",
       "global (latitude / longitude, needs a datum) or local (MAV_FRAME_LOCAL_NED); default: "
       "what the vehicle's autopilot takes.",
       "global|local"},
      {"handshake-timeout", "MISSION_COUNT -> first request timeout, ms (default 1500).", "MS",
       "1500"},
      {"item-timeout",
       "Give up when the vehicle has not asked for an item this long, ms (default 10000; "
       "ArduPilot itself gives up after 8 s).",
       "MS", "10000"},
      {"retries", "MISSION_COUNT resends before the upload fails (default 5).", "N", "5"},
      {"signing-key",
       "MAVLink 2 signing with the key in FILE (made by `bulldozer key new FILE`, mode 0600; the "
       "vehicle holds the same key): every frame sent is signed, only frames signed with the key "
       "are read. The signing clock's state is kept in "
       "$XDG_STATE_HOME/bulldozer/bulldozer-send.signing-clock. Without a key, signed frames are "
       "dropped.",
       "FILE"},
      {"signing-passphrase-file",
       "As --signing-key, with the key derived from the passphrase on the first line of FILE "
       "(SHA-256, as MAVProxy and Mission Planner derive it; mode 0600).",
       "FILE"},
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
                     "--path CSV [--map FILE] [--world] [--start] [--signing-key FILE] [options]");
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
