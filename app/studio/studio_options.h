// SPDX-License-Identifier: MIT
// bulldozer-studio's command-line options, declared once (main.cpp reads them).
#pragma once

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QString>
#include <optional>

namespace bd {

struct StudioOptions {
  QCommandLineOption screenshot{
      QStringLiteral("screenshot"),
      QStringLiteral("Render the window with FILE planned to <png> and exit."),
      QStringLiteral("png")};
  QCommandLineOption size{QStringLiteral("size"),
                          QStringLiteral("Window size for --screenshot (default 1400x900)."),
                          QStringLiteral("WxH"), QStringLiteral("1400x900")};
  QCommandLineOption measure{
      QStringLiteral("measure-replans"),
      QStringLiteral(
          "Drag the goal around FILE for <seconds> in live mode, print re-plans per second, exit."),
      QStringLiteral("seconds")};
  QCommandLineOption strokes{
      QStringLiteral("measure-strokes"),
      QStringLiteral("Open FILE, drag a brush over it at 100% zoom for <seconds>, print the open "
                     "time and strokes and repaints per second, exit."),
      QStringLiteral("seconds")};
  QCommandLineOption dock{QStringLiteral("dock"),
                          QStringLiteral("With --screenshot: also open the dock <name> (fill, "
                                         "compare, tracking, history, robot)."),
                          QStringLiteral("name")};
  QCommandLineOption connectTo{
      QStringLiteral("connect"),
      QStringLiteral("Connect the Robot panel to <link>: udp:HOST:PORT (listen there, e.g. "
                     "udp:127.0.0.1:14550), tcp:HOST:PORT (connect there, e.g. tcp:127.0.0.1:5760) "
                     "or serial:DEVICE[@BAUD]. With --screenshot: wait for the robot, send the "
                     "planned path, start it, and grab after 3 s of driving."),
      QStringLiteral("link")};
  QCommandLineOption language{
      QStringLiteral("language"),
      QStringLiteral("The language of the window: en, de, ar or system (default: the one chosen "
                     "in View > Language, else the system's; English for --screenshot)."),
      QStringLiteral("code")};
  QCommandLineOption autosaveSeconds{
      QStringLiteral("autosave-seconds"),
      QStringLiteral("Autosave unsaved work every <n> seconds (default 60)."), QStringLiteral("n")};
  QCommandLineOption paintObstacleAt{
      QStringLiteral("paint-obstacle"),
      QStringLiteral("After opening FILE, paint pixel COL,ROW as an obstacle (one undoable edit; "
                     "for scripts and tests)."),
      QStringLiteral("COL,ROW")};
  QCommandLineOption restoreTo{
      QStringLiteral("restore-recovery-to"),
      QStringLiteral("Restore the work a crash left (what the next start offers), save it to "
                     "<file> as a scenario and exit; exit 3 when there is none."),
      QStringLiteral("file")};
  QCommandLineOption tab{
      QStringLiteral("tab"),
      QStringLiteral("With --screenshot --dock fill: render only the Fill dock's view <name> "
                     "(blocks, field2d, field3d, construction)."),
      QStringLiteral("name")};
  QCommandLineOption step{
      QStringLiteral("step"),
      QStringLiteral("With --screenshot --dock fill: show step <k> (0 = before the fill, the "
                     "default; the fill's steps, then the path construction's; 'last' the last)."),
      QStringLiteral("k")};
  QCommandLineOption exportAnimation{
      QStringLiteral("export-animation"),
      QStringLiteral("Plan FILE and write the Fill dock's view (--dock fill --tab NAME, default "
                     "blocks) at each step to <file>, one frame per step with its caption: an "
                     "animated GIF (.gif) or an MP4 video (.mp4); exit. The frame is --size less "
                     "the dock's controls. --tab field3d needs OpenGL (xvfb-run, "
                     "QT_QPA_PLATFORM=xcb)."),
      QStringLiteral("file")};
  QCommandLineOption steps{
      QStringLiteral("steps"),
      QStringLiteral("With --export-animation: the steps A..B (default: every step, 0 to the "
                     "last)."),
      QStringLiteral("A..B")};
  QCommandLineOption fps{QStringLiteral("fps"),
                         QStringLiteral("With --export-animation: frames per second, 1..50 "
                                        "(default 4)."),
                         QStringLiteral("N")};

  // Adds every option to `parser`, in the order --help lists them.
  void addTo(QCommandLineParser& parser) const {
    parser.addOption(screenshot);
    parser.addOption(measure);
    parser.addOption(strokes);
    parser.addOption(size);
    parser.addOption(dock);
    parser.addOption(tab);
    parser.addOption(step);
    parser.addOption(exportAnimation);
    parser.addOption(steps);
    parser.addOption(fps);
    parser.addOption(connectTo);
    parser.addOption(language);
    parser.addOption(autosaveSeconds);
    parser.addOption(paintObstacleAt);
    parser.addOption(restoreTo);
  }
};

// The option's value when it was given, else nothing.
inline std::optional<QString> optionalValue(const QCommandLineParser& parser,
                                            const QCommandLineOption& option) {
  return parser.isSet(option) ? std::optional<QString>(parser.value(option)) : std::nullopt;
}

}  // namespace bd
