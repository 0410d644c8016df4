// SPDX-License-Identifier: MIT
// bulldozer-studio [FILE] [--screenshot out.png [--dock fill|tracking|history|robot]
// [--tab blocks|field2d|field3d|construction] [--step K]]
// [--export-animation out.gif|out.mp4 --dock fill [--tab ...] [--steps A..B] [--fps N]]
// [--measure-replans SECONDS | --measure-strokes SECONDS]
// [--connect udp:HOST:PORT | tcp:HOST:PORT | serial:DEVICE[@BAUD]]: the application, or one
// rendered frame of it.
// --autosave-seconds, --paint-obstacle and --restore-recovery-to: see recovery_hooks.h.
// A screenshot with --connect exits 2 when the robot did not come online or refused the path (the
// frame is written all the same, showing why).
#include <QApplication>
#include <QCommandLineParser>
#include <QDockWidget>
#include <QElapsedTimer>
#include <cstdio>

#include "app/studio/harness/recovery_hooks.h"
#include "app/studio/harness/replan_benchmark.h"
#include "app/studio/harness/robot_screenshot.h"
#include "app/studio/harness/screenshot.h"
#include "app/studio/harness/stroke_benchmark.h"
#include "app/studio/studio_options.h"
#include "bulldozer/version.h"
#include "widgets/mainwindow/app_icons.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/mainwindow/translation.h"
#include "widgets/robot/robot_panel.h"

int main(int argc, char* argv[]) {
  // --help and --version print and exit: they need no display (over ssh, in a terminal).
  for (int i = 1; i < argc; ++i) {
    const QByteArray arg(argv[i]);
    if ((arg == "-h" || arg == "--help" || arg == "--help-all" || arg == "-v" ||
         arg == "--version") &&
        qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
      qputenv("QT_QPA_PLATFORM", "offscreen");
  }
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("BulldozerStudio"));
  QApplication::setApplicationName(QStringLiteral("bulldozer-studio"));
  QApplication::setApplicationDisplayName(QStringLiteral("Bulldozer Studio"));
  QApplication::setApplicationVersion(QString::fromLatin1(bd::kVersionString));
  // The desktop entry (resources/io.github.bulldozerstudio.BulldozerStudio.desktop) and its icon.
  QGuiApplication::setDesktopFileName(QStringLiteral("io.github.bulldozerstudio.BulldozerStudio"));
  QApplication::setWindowIcon(bd::applicationIcon());

  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral(
      "Draw and edit maps, place start and goal, plan with the Bulldozer technique."));
  parser.addHelpOption();
  parser.addVersionOption();
  const bd::StudioOptions o;
  o.addTo(parser);
  parser.addPositionalArgument(QStringLiteral("FILE"),
                               QStringLiteral("A map or scenario file (default: maps/map4.yaml)."));
  parser.process(app);
  const QStringList files = parser.positionalArguments();
  if (files.size() > 1) {
    std::fprintf(stderr, "bulldozer-studio: give at most one FILE\n");
    return 1;
  }

  if ((parser.isSet(o.steps) || parser.isSet(o.fps)) && !parser.isSet(o.exportAnimation)) {
    std::fprintf(stderr, "bulldozer-studio: --steps and --fps need --export-animation FILE\n");
    return 1;
  }
  const bool shot = parser.isSet(o.screenshot) || parser.isSet(o.measure) ||
                    parser.isSet(o.strokes) || parser.isSet(o.exportAnimation);
  // A screenshot is English unless asked otherwise, so it looks the same on every machine. The
  // command line's choice is for this run only; the Language menu's is kept.
  if (parser.isSet(o.language)) {
    const QString code = parser.value(o.language);
    if (code != QLatin1String("system") && !bd::offeredLanguages().contains(code)) {
      std::fprintf(stderr, "bulldozer-studio: --language: '%s' is not one of en, de, ar, system\n",
                   qPrintable(code));
      return 1;
    }
    bd::setLanguage(code);
  } else {
    bd::setLanguage(shot ? QStringLiteral("en") : bd::storedLanguage());
  }
  bd::LinkConfig link;
  if (parser.isSet(o.connectTo)) {
    QString error;
    if (!bd::parseConnectOption(parser.value(o.connectTo), &link, &error)) {
      std::fprintf(stderr, "bulldozer-studio: %s\n", qPrintable(error));
      return 1;
    }
  }
  bd::ScreenshotPrompter screenshotPrompter;
  bd::RecoveryPrompter recoveryPrompter;
  bd::MainWindow::Options options;
  options.restoreSettings = !shot;  // a screenshot looks the same on every machine
  if (shot)
    options.prompter = &screenshotPrompter;  // no dialog may wait for an answer
  if (parser.isSet(o.autosaveSeconds)) {
    bool ok = false;
    const double seconds = parser.value(o.autosaveSeconds).toDouble(&ok);
    if (!ok || !(seconds > 0.0) || seconds > 86400.0) {
      std::fprintf(stderr, "bulldozer-studio: --autosave-seconds: '%s' is not 0..86400 seconds\n",
                   qPrintable(parser.value(o.autosaveSeconds)));
      return 1;
    }
    options.autosaveMs = static_cast<int>(seconds * 1000.0);
  }
  if (parser.isSet(o.restoreTo)) {
    options.prompter = &recoveryPrompter;
    options.restoreSettings = false;
    bd::MainWindow window(options);
    return bd::restoreRecoveryTo(window, recoveryPrompter, parser.value(o.restoreTo));
  }
  bd::MainWindow window(options);
  bool restored = false;
  if (!shot)
    restored = window.offerRecovery();
  if (parser.isSet(o.strokes)) {
    window.resize(1400, 900);
    window.show();
  }
  QElapsedTimer openClock;
  openClock.start();
  if (!restored) {
    const bool opened = files.isEmpty() ? window.openDefaultMap() : window.openFile(files.front());
    if (!opened && shot) {
      // A screenshot of no map shows nothing (without FILE: the maps are not installed).
      if (files.isEmpty())
        std::fprintf(stderr, "bulldozer-studio: the default map maps/map4.yaml was not found\n");
      return 1;
    }
  }
  const double openMs = openClock.nsecsElapsed() / 1e6;
  if (parser.isSet(o.paintObstacleAt) &&
      !bd::paintObstacle(window, parser.value(o.paintObstacleAt)))
    return 1;
  if (parser.isSet(o.strokes)) {
    const double seconds = parser.value(o.strokes).toDouble();
    return bd::measureStrokes(window, seconds > 0 ? seconds : 3.0, openMs);
  }
  if (parser.isSet(o.measure)) {
    window.show();
    return bd::measureReplans(
        window, parser.value(o.measure).toDouble() > 0 ? parser.value(o.measure).toDouble() : 3.0);
  }
  if (shot) {
    bd::ScreenshotRequest request;
    request.out = parser.value(o.screenshot);
    request.size = parser.value(o.size);
    request.dock = bd::optionalValue(parser, o.dock);
    request.tab = bd::optionalValue(parser, o.tab);
    request.step = bd::optionalValue(parser, o.step);
    request.animation = bd::optionalValue(parser, o.exportAnimation);
    request.steps = bd::optionalValue(parser, o.steps);
    request.fps = bd::optionalValue(parser, o.fps);
    if (parser.isSet(o.connectTo))
      request.link = link;
    return bd::takeScreenshot(window, request);
  }
  window.show();
  if (parser.isSet(o.connectTo)) {
    if (auto* d = window.findChild<QDockWidget*>(QStringLiteral("robotDock")))
      d->show();
    window.robotPanel()->connectTo(link);
  }
  return app.exec();
}
