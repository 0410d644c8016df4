// SPDX-License-Identifier: MIT
// `bulldozer-robot-sim`: the vehicle side of the robot link (planner/link/PROTOCOL.md). Command
// line and wiring only: the vehicle is planner/vehicle_sim/simulated_vehicle.h, the link transport/.
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QStringList>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "bulldozer/version.h"
#include "planner/core/geo_datum.h"
#include "planner/core/input_error.h"
#include "planner/link/autopilot.h"
#include "planner/link/mission_csv.h"
#include "planner/map/atomic_file.h"
#include "planner/map/map_io.h"
#include "planner/tracking/robot_profile.h"
#include "transport/link_signing.h"
#include "transport/pty_master_transport.h"
#include "transport/serial_transport.h"
#include "transport/tcp_transport.h"
#include "transport/udp_transport.h"
#include "transport/vehicle_link.h"

namespace {

using bd::InputError;

struct SimOptions {
  bd::mav::VehicleOptions vehicle;
  std::unique_ptr<bd::Transport> transport;
  QString missionOut;
  bool quiet = false;
  std::optional<bd::mav::SigningKey> signingKey;
};

double parseNumber(const QString& text, const QString& option) {
  bool ok = false;
  const double value = text.trimmed().toDouble(&ok);
  if (!ok || !std::isfinite(value))
    throw InputError(("--" + option + ": '" + text + "' is not a number").toStdString());
  return value;
}

bd::Pose2 parsePose(const QString& text) {
  const QStringList parts = text.split(',');
  if (parts.size() != 3)
    throw InputError(("--start-pose: '" + text + "' is not X,Y,THETA").toStdString());
  return {parseNumber(parts[0], "start-pose"), parseNumber(parts[1], "start-pose"),
          parseNumber(parts[2], "start-pose")};
}

// --tcp-listen PORT (on 127.0.0.1) or HOST:PORT.
std::unique_ptr<bd::Transport> makeTcpListener(const QString& text) {
  bool ok = false;
  const uint port = text.toUInt(&ok);
  std::optional<bd::HostPort> address;
  if (ok && port <= 65535)
    address = bd::HostPort{QStringLiteral("127.0.0.1"), static_cast<quint16>(port)};
  else
    address = bd::parseHostPort(text);
  if (!address)
    throw InputError(("--tcp-listen: '" + text + "' is not PORT or HOST:PORT").toStdString());
  return std::make_unique<bd::TcpTransport>(bd::TcpTransport::Role::Listen, address->host,
                                            address->port);
}

std::unique_ptr<bd::Transport> makeSimTransport(const QCommandLineParser& args) {
  const int chosen = int(args.isSet("port")) + int(args.isSet("udp")) + int(args.isSet("pty")) +
                     int(args.isSet("tcp-listen"));
  if (chosen != 1)
    throw InputError(
        "give exactly one of --port DEVICE, --udp HOST:PORT, --pty or --tcp-listen PORT");
  if (args.isSet("port")) {
    const double baud = parseNumber(args.value("baud"), "baud");
    if (baud < 1 || baud != std::floor(baud))
      throw InputError(("--baud: '" + args.value("baud") + "' is not a baud rate").toStdString());
    return std::make_unique<bd::SerialTransport>(args.value("port"), static_cast<int>(baud));
  }
  if (args.isSet("udp")) {
    const QString text = args.value("udp");
    const std::optional<bd::HostPort> address = bd::parseHostPort(text);
    if (!address)
      throw InputError(("--udp: '" + text + "' is not HOST:PORT").toStdString());
    return std::make_unique<bd::UdpTransport>(bd::UdpTransport::Role::Send, address->host,
                                              address->port);
  }
  if (args.isSet("tcp-listen"))
    return makeTcpListener(args.value("tcp-listen"));
  return std::make_unique<bd::PtyMasterTransport>();
}

SimOptions parseOptions(const QCommandLineParser& args) {
  SimOptions o;
  o.transport = makeSimTransport(args);
  const std::string profileName = args.value("profile").toStdString();
  const auto profile = bd::findRobotProfile(profileName);
  if (!profile) {
    std::string known;
    for (const std::string& name : bd::robotProfileNames())
      known += (known.empty() ? "" : ", ") + name;
    throw InputError("--profile: unknown profile '" + profileName + "' (known: " + known + ")");
  }
  o.vehicle.profile = *profile;
  o.vehicle.speedFactor = parseNumber(args.value("speed-factor"), "speed-factor");
  if (o.vehicle.speedFactor <= 0)
    throw InputError("--speed-factor: must be positive, got " +
                     args.value("speed-factor").toStdString());
  if (args.isSet("start-pose"))
    o.vehicle.initialPose = parsePose(args.value("start-pose"));
  if (args.isSet("map")) {
    const bd::LoadedMap map = bd::loadMap(args.value("map").toStdString());
    o.vehicle.map = map.grid;
    o.vehicle.datum = map.grid.datum();
    if (map.start)
      o.vehicle.initialPosition = map.grid.toWorld(*map.start);
  }
  if (args.isSet("datum"))
    o.vehicle.datum = bd::parseDatum(args.value("datum").toStdString(), "--datum");
  const std::string autopilot = args.value("autopilot").toStdString();
  const std::optional<bd::mav::Autopilot> chosen = bd::mav::parseAutopilot(autopilot);
  if (!chosen)
    throw InputError("--autopilot: '" + autopilot + "' is not ardupilot, px4 or generic");
  o.vehicle.autopilot = *chosen;
  if (*chosen != bd::mav::Autopilot::Generic && !o.vehicle.datum)
    throw InputError("--autopilot " + autopilot +
                     " takes global waypoints: give --datum LAT,LON[,HEADING] or a --map with a "
                     "datum");
  if (args.isSet("prearm-fail"))
    o.vehicle.prearmFailure = args.value("prearm-fail").toStdString();
  if (args.isSet("gcs-failsafe")) {
    o.vehicle.gcsFailsafeTimeout = parseNumber(args.value("gcs-failsafe"), "gcs-failsafe");
    if (o.vehicle.gcsFailsafeTimeout < 0)
      throw InputError("--gcs-failsafe: must be 0 (off) or a positive number of seconds");
  }
  o.signingKey = bd::readSigningOption(args.value("signing-key"),
                                       args.value("signing-passphrase-file"));
  o.missionOut = args.value("mission-out");
  o.quiet = args.isSet("quiet");
  return o;
}

void addOptions(QCommandLineParser& p) {
  p.setApplicationDescription(
      "The vehicle side of the robot link: a simulated differential-drive robot that takes a "
      "MAVLink 2 mission upload, drives it with the tracking controller on MISSION_START and "
      "reports its pose (planner/link/PROTOCOL.md).");
  p.addHelpOption();
  p.addVersionOption();
  p.addOptions({
      {"port", "Serial device to talk on (8N1).", "DEVICE"},
      {"baud", "Serial baud rate (default 115200).", "B", "115200"},
      {"udp", "Send to a ground station listening on HOST:PORT (e.g. 127.0.0.1:14550).",
       "HOST:PORT"},
      {"pty",
       "Make a pseudo-terminal and print its device path as the first line: open it "
       "with --port elsewhere."},
      {"tcp-listen",
       "Listen on TCP 127.0.0.1:PORT (or HOST:PORT; 0: any free port) for one ground station at "
       "a time, as ArduPilot SITL does on 5760 (connect with `bulldozer send --tcp`).",
       "PORT"},
      {"map",
       "Map file: corners keep the robot's clearance on it; the robot starts on the file's "
       "default start when it gives one.",
       "FILE"},
      {"profile", "Robot profile (default p3dx).", "NAME", "p3dx"},
      {"speed-factor", "Simulated time runs F times faster than the wall clock (default 1).", "F",
       "1"},
      {"mission-out", "Written after every accepted upload: seq,x,y in metres (map frame).",
       "FILE"},
      {"start-pose",
       "Initial pose in the map frame: metres, metres, radians. Default: the --map file's start, "
       "facing the first waypoint once the first mission arrives; without one, the robot is "
       "placed on the first waypoint of the first accepted mission, facing the next, as if "
       "carried there (at 0,0,0 until then).",
       "X,Y,THETA"},
      {"autopilot",
       "Behave as this autopilot's source does (planner/link/PROTOCOL.md, \"Autopilots\"): "
       "ardupilot (Rover: global waypoints, home at seq 0, modes AUTO/HOLD, arm to drive), px4, "
       "or generic (this project's own command set; the default).",
       "NAME", "generic"},
      {"datum",
       "The map frame's origin on the Earth (degrees latitude, longitude, and the heading of the "
       "map's +y axis from true north); overrides the --map file's. Needed by ardupilot and px4.",
       "LAT,LON[,HEADING]"},
      {"prearm-fail",
       "Refuse every arming with this reason (\"PreArm: TEXT\" as ArduPilot says it, "
       "\"Preflight Fail: TEXT\" as PX4 does).",
       "TEXT"},
      {"gcs-failsafe",
       "Hold after this many seconds without a ground-station heartbeat, once one was seen (as "
       "ArduPilot's FS_GCS_ENABLE with FS_ACTION Hold); 0: off, the default.",
       "SEC"},
      {"signing-key",
       "MAVLink 2 signing with the key in FILE (made by `bulldozer key new FILE`, mode 0600): "
       "every frame sent is signed, only frames signed with the key are obeyed. The signing "
       "clock's state is kept in $XDG_STATE_HOME/bulldozer/bulldozer-robot-sim.signing-clock. "
       "Without a key, signed frames are dropped.",
       "FILE"},
      {"signing-passphrase-file",
       "As --signing-key, with the key derived from the passphrase on the first line of FILE "
       "(SHA-256, as MAVProxy and Mission Planner derive it; mode 0600).",
       "FILE"},
      {"quiet", "Print no event lines."},
  });
}

void writeMission(const QString& path, const std::vector<bd::mav::MissionItemInt>& mission,
                  const bd::mav::MissionEncoding& encoding) {
  try {
    bd::writeFileAtomically(path.toStdString(), bd::mav::formatMissionCsv(mission, encoding));
  } catch (const InputError& e) {
    std::cerr << "bulldozer-robot-sim: " << e.what() << std::endl;
  }
}

}  // namespace

int main(int argc, char* argv[]) {
  QCoreApplication app(argc, argv);
  QCoreApplication::setApplicationName("bulldozer-robot-sim");
  QCommandLineParser parser;
  addOptions(parser);
  if (!parser.parse(app.arguments())) {
    std::cerr << "bulldozer-robot-sim: " << parser.errorText().toStdString() << std::endl;
    return 1;
  }
  if (parser.isSet("version")) {
    std::cout << "bulldozer-robot-sim " << bd::kVersionString << std::endl;
    return 0;
  }
  if (parser.isSet("help")) {
    // Qt's first line names the executable's path and no option; say how it is called instead.
    const QString help = parser.helpText();
    std::cout << "Usage: bulldozer-robot-sim --port DEVICE [--baud B] | --udp HOST:PORT | --pty |\n"
                 "       --tcp-listen PORT\n"
                 "       [--map FILE] [--profile NAME] [--speed-factor F] [--mission-out FILE]\n"
                 "       [--start-pose X,Y,THETA] [--autopilot ardupilot|px4|generic]\n"
                 "       [--datum LAT,LON[,HEADING]] [--prearm-fail TEXT] [--gcs-failsafe SEC]\n"
                 "       [--signing-key FILE | --signing-passphrase-file FILE] [--quiet]\n"
              << help.mid(help.indexOf('\n') + 1).toStdString();
    return 0;
  }
  std::optional<bd::VehicleLink> link;
  SimOptions options;
  try {
    options = parseOptions(parser);
    link.emplace(options.vehicle, std::move(options.transport));
    if (options.signingKey)
      link->setSigning(options.signingKey,
                       bd::signingClockFile(QStringLiteral("bulldozer-robot-sim")).toStdString());
  } catch (const InputError& e) {
    std::cerr << "bulldozer-robot-sim: " << e.what() << std::endl;
    return 1;
  }
  QObject::connect(&*link, &bd::VehicleLink::errorOccurred, [](const QString& message) {
    std::cerr << "bulldozer-robot-sim: " << message.toStdString() << std::endl;
  });
  if (!options.quiet)
    QObject::connect(&*link, &bd::VehicleLink::eventOccurred, [](int, int, const QString& text) {
      std::cout << text.toStdString() << std::endl;
    });
  if (auto* tcp = qobject_cast<bd::TcpTransport*>(&link->transport()); tcp && !options.quiet) {
    QObject::connect(tcp, &bd::TcpTransport::clientConnected, [](const QString& peer) {
      std::cout << "ground station " << peer.toStdString() << " connected" << std::endl;
    });
    QObject::connect(tcp, &bd::TcpTransport::clientDisconnected, [](const QString& peer) {
      std::cout << "ground station " << peer.toStdString() << " disconnected" << std::endl;
    });
  }
  if (!options.missionOut.isEmpty())
    QObject::connect(
        &*link, &bd::VehicleLink::missionAccepted,
        [path = options.missionOut, encoding = link->vehicle().missionEncoding()](
            const auto& mission) { writeMission(path, mission, encoding); });
  if (!link->start())
    return 1;  // errorOccurred printed why
  if (auto* pty = qobject_cast<bd::PtyMasterTransport*>(&link->transport()))
    std::cout << pty->slavePath().toStdString() << std::endl;
  else
    std::cout << link->transport().description().toStdString() << std::endl;
  return app.exec();
}
