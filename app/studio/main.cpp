// SPDX-License-Identifier: MIT
// bulldozer-studio [FILE] [--screenshot out.png [--dock fill|tracking|history|robot]
// [--tab blocks|field2d|field3d|construction] [--step K]]
// [--measure-replans SECONDS | --measure-strokes SECONDS]
// [--connect udp:HOST:PORT | serial:DEVICE[@BAUD]]: the application, or one rendered frame of it.
// --autosave-seconds, --paint-obstacle and --restore-recovery-to: see recovery_hooks.h.
// A screenshot with --connect exits 2 when the robot did not come online or refused the path (the
// frame is written all the same, showing why).
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>
#include <cstdio>

#include "app/studio/compare_screenshot.h"
#include "app/studio/dock_screenshot.h"
#include "app/studio/recovery_hooks.h"
#include "app/studio/replan_benchmark.h"
#include "app/studio/robot_screenshot.h"
#include "app/studio/stroke_benchmark.h"
#include "bulldozer/version.h"
#include "widgets/mainwindow/app_icons.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/mainwindow/translation.h"
#include "widgets/planning/plan_controller.h"
#include "widgets/robot/robot_panel.h"

namespace {

// Waits until the window shows the newest plan (or `timeoutMs` passes).
void waitForPlan(bd::MainWindow& window) {
  QEventLoop loop;
  QTimer timeout;
  timeout.setSingleShot(true);
  QObject::connect(&timeout, &QTimer::timeout, &loop, &QEventLoop::quit);
  QObject::connect(&window, &bd::MainWindow::planShown, &loop, [&] {
    if (!window.planController()->isBusy())
      loop.quit();
  });
  window.plan();
  timeout.start(30000);
  loop.exec();
}

// Saves a grab of the window, once the last repaint and the docks that follow the plan after a
// short debounce have landed.
int grabWindow(bd::MainWindow& window, const QString& out) {
  QEventLoop loop;
  QTimer::singleShot(600, &loop, &QEventLoop::quit);
  loop.exec();
  if (!window.grab().save(out)) {
    std::fprintf(stderr, "bulldozer-studio: cannot write the screenshot %s\n", qPrintable(out));
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char* argv[]) {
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
  QCommandLineOption screenshot(
      QStringLiteral("screenshot"),
      QStringLiteral("Render the window with FILE planned to <png> and exit."),
      QStringLiteral("png"));
  QCommandLineOption size(QStringLiteral("size"),
                          QStringLiteral("Window size for --screenshot (default 1400x900)."),
                          QStringLiteral("WxH"), QStringLiteral("1400x900"));
  QCommandLineOption measure(
      QStringLiteral("measure-replans"),
      QStringLiteral(
          "Drag the goal around FILE for <seconds> in live mode, print re-plans per second, exit."),
      QStringLiteral("seconds"));
  QCommandLineOption strokes(
      QStringLiteral("measure-strokes"),
      QStringLiteral("Open FILE, drag a brush over it at 100% zoom for <seconds>, print the open "
                     "time and strokes and repaints per second, exit."),
      QStringLiteral("seconds"));
  QCommandLineOption dock(
      QStringLiteral("dock"),
      QStringLiteral(
          "With --screenshot: also open the dock <name> (fill, tracking, history, robot)."),
      QStringLiteral("name"));
  QCommandLineOption connectTo(
      QStringLiteral("connect"),
      QStringLiteral("Connect the Robot panel to <link>: udp:HOST:PORT (listen there, e.g. "
                     "udp:127.0.0.1:14550) or serial:DEVICE[@BAUD]. With --screenshot: wait for "
                     "the robot, send the planned path, start it, and grab after 3 s of driving."),
      QStringLiteral("link"));
  parser.addOption(screenshot);
  parser.addOption(measure);
  parser.addOption(strokes);
  parser.addOption(size);
  QCommandLineOption language(
      QStringLiteral("language"),
      QStringLiteral("The language of the window: en, de, ar or system (default: the one chosen "
                     "in View > Language, else the system's; English for --screenshot)."),
      QStringLiteral("code"));
  QCommandLineOption autosaveSeconds(
      QStringLiteral("autosave-seconds"),
      QStringLiteral("Autosave unsaved work every <n> seconds (default 60)."), QStringLiteral("n"));
  QCommandLineOption paintObstacleAt(
      QStringLiteral("paint-obstacle"),
      QStringLiteral("After opening FILE, paint pixel COL,ROW as an obstacle (one undoable edit; "
                     "for scripts and tests)."),
      QStringLiteral("COL,ROW"));
  QCommandLineOption restoreTo(
      QStringLiteral("restore-recovery-to"),
      QStringLiteral("Restore the work a crash left (what the next start offers), save it to "
                     "<file> as a scenario and exit; exit 3 when there is none."),
      QStringLiteral("file"));
  QCommandLineOption tab(
      QStringLiteral("tab"),
      QStringLiteral("With --screenshot --dock fill: render only the Fill dock's view <name> "
                     "(blocks, field2d, field3d, construction)."),
      QStringLiteral("name"));
  QCommandLineOption step(
      QStringLiteral("step"),
      QStringLiteral("With --screenshot --dock fill: show step <k> (0 = before the fill; the "
                     "fill's steps, then the path construction's)."),
      QStringLiteral("k"));
  parser.addOption(dock);
  parser.addOption(tab);
  parser.addOption(step);
  parser.addOption(connectTo);
  parser.addOption(language);
  parser.addOption(autosaveSeconds);
  parser.addOption(paintObstacleAt);
  parser.addOption(restoreTo);
  parser.addPositionalArgument(QStringLiteral("FILE"),
                               QStringLiteral("A map or scenario file (default: maps/map4.yaml)."));
  parser.process(app);
  const QStringList files = parser.positionalArguments();
  if (files.size() > 1) {
    std::fprintf(stderr, "bulldozer-studio: give at most one FILE\n");
    return 1;
  }

  const bool shot =
      parser.isSet(screenshot) || parser.isSet(measure) || parser.isSet(strokes);
  // A screenshot is English unless asked otherwise, so it looks the same on every machine. The
  // command line's choice is for this run only; the Language menu's is kept.
  if (parser.isSet(language)) {
    const QString code = parser.value(language);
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
  if (parser.isSet(connectTo)) {
    QString error;
    if (!bd::parseConnectOption(parser.value(connectTo), &link, &error)) {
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
  if (parser.isSet(autosaveSeconds)) {
    bool ok = false;
    const double seconds = parser.value(autosaveSeconds).toDouble(&ok);
    if (!ok || !(seconds > 0.0) || seconds > 86400.0) {
      std::fprintf(stderr, "bulldozer-studio: --autosave-seconds: '%s' is not 0..86400 seconds\n",
                   qPrintable(parser.value(autosaveSeconds)));
      return 1;
    }
    options.autosaveMs = static_cast<int>(seconds * 1000.0);
  }
  if (parser.isSet(restoreTo)) {
    options.prompter = &recoveryPrompter;
    options.restoreSettings = false;
    bd::MainWindow window(options);
    return bd::restoreRecoveryTo(window, recoveryPrompter, parser.value(restoreTo));
  }
  bd::MainWindow window(options);
  bool restored = false;
  if (!shot)
    restored = window.offerRecovery();
  if (parser.isSet(strokes)) {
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
  if (parser.isSet(paintObstacleAt) && !bd::paintObstacle(window, parser.value(paintObstacleAt)))
    return 1;
  if (parser.isSet(strokes)) {
    const double seconds = parser.value(strokes).toDouble();
    return bd::measureStrokes(window, seconds > 0 ? seconds : 3.0, openMs);
  }
  if (parser.isSet(measure)) {
    window.show();
    return bd::measureReplans(
        window, parser.value(measure).toDouble() > 0 ? parser.value(measure).toDouble() : 3.0);
  }
  if (shot) {
    const QStringList wh = parser.value(size).split('x');
    window.resize(wh.value(0).toInt() > 0 ? wh.value(0).toInt() : 1400,
                  wh.value(1).toInt() > 0 ? wh.value(1).toInt() : 900);
    bd::DockShot dockShot;
    if (parser.isSet(dock) || parser.isSet(tab) || parser.isSet(step)) {
      QString problem;
      if (!bd::parseDockShot(parser.value(dock), parser.value(tab), parser.isSet(step),
                             parser.value(step), &dockShot, &problem) ||
          !bd::showDockForScreenshot(window, dockShot, window.width(), window.height(),
                                     &problem)) {
        std::fprintf(stderr, "bulldozer-studio: %s\n", qPrintable(problem));
        return 1;
      }
      // The Robot panel's log needs the column's height: History makes room for it.
      auto* history = window.findChild<QDockWidget*>(QStringLiteral("historyDock"));
      if (parser.value(dock) == QLatin1String("robot") && history)
        history->hide();
    }
    window.show();
    waitForPlan(window);
    if (parser.value(dock) == QLatin1String("compare") && !bd::runCompareForScreenshot(window))
      return 1;
    if (dockShot.viewOnly())
      return bd::grabDockView(window, dockShot, parser.value(screenshot));
    const bool drove = !parser.isSet(connectTo) || bd::driveRobotForScreenshot(window, link, 3000);
    const int grabbed = grabWindow(window, parser.value(screenshot));
    return grabbed != 0 ? grabbed : drove ? 0 : 2;
  }
  window.show();
  if (parser.isSet(connectTo)) {
    if (auto* d = window.findChild<QDockWidget*>(QStringLiteral("robotDock")))
      d->show();
    window.robotPanel()->connectTo(link);
  }
  return app.exec();
}
