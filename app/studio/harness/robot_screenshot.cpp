// SPDX-License-Identifier: MIT
#include "app/studio/harness/robot_screenshot.h"

#include <QEventLoop>
#include <QTimer>
#include <cstdio>

#include "widgets/mainwindow/main_window.h"
#include "widgets/robot/robot_panel.h"

namespace bd {

namespace {

// Runs the event loop until `done` turns true after one of `sender`'s `signal`s, or `timeoutMs`.
template <typename Sender, typename Signal, typename Done>
bool waitFor(Sender* sender, Signal signal, Done done, int timeoutMs) {
  if (done())
    return true;
  QEventLoop loop;
  QTimer::singleShot(timeoutMs, &loop, &QEventLoop::quit);
  QObject::connect(sender, signal, &loop, [&] {
    if (done())
      loop.quit();
  });
  loop.exec();
  return done();
}

void pause(int ms) {
  QEventLoop loop;
  QTimer::singleShot(ms, &loop, &QEventLoop::quit);
  loop.exec();
}

}  // namespace

bool parseConnectOption(const QString& text, LinkConfig* config, QString* error) {
  LinkConfig c;
  const bool udp = text.startsWith(QLatin1String("udp:"));
  if (udp || text.startsWith(QLatin1String("tcp:"))) {
    const std::optional<HostPort> address = parseHostPort(text.mid(4));
    if (!address) {
      *error = QStringLiteral("--connect %1: write %2:HOST:PORT, e.g. %2:127.0.0.1:%3")
                   .arg(text, text.left(3))
                   .arg(udp ? 14550 : 5760);
      return false;
    }
    c.kind = udp ? LinkConfig::Kind::Udp : LinkConfig::Kind::Tcp;
    c.host = address->host;
    c.port = address->port;
  } else if (text.startsWith(QLatin1String("serial:")) && text.size() > 7) {
    c.kind = LinkConfig::Kind::Serial;
    c.device = text.mid(7);
    const int at = c.device.lastIndexOf('@');
    if (at > 0) {
      bool ok = false;
      c.baud = c.device.mid(at + 1).toInt(&ok);
      c.device.truncate(at);
      if (!ok || c.baud <= 0) {
        *error = QStringLiteral("--connect %1: the baud rate is not a number").arg(text);
        return false;
      }
    }
  } else {
    *error =
        QStringLiteral("--connect %1: write udp:HOST:PORT, tcp:HOST:PORT or serial:DEVICE[@BAUD]")
            .arg(text);
    return false;
  }
  *config = c;
  return true;
}

bool driveRobotForScreenshot(MainWindow& window, const LinkConfig& config, int driveMs) {
  RobotPanel* panel = window.robotPanel();
  panel->connectTo(config);
  if (!waitFor(
          panel, &RobotPanel::linkStateChanged, [panel] { return panel->isOnline(); }, 20000)) {
    std::fprintf(stderr, "bulldozer-studio: no robot came online on %s\n",
                 qPrintable(describe(config)));
    return false;
  }
  bool finished = false, accepted = false;
  const auto watch =
      QObject::connect(panel, &RobotPanel::uploadFinished, panel, [&](bool ok, const QString& why) {
        finished = true;
        accepted = ok;
        if (!ok)
          std::fprintf(stderr, "bulldozer-studio: the upload failed: %s\n", qPrintable(why));
      });
  if (window.sendPathToRobot())
    waitFor(
        panel, &RobotPanel::uploadFinished, [&] { return finished; }, 60000);
  QObject::disconnect(watch);
  if (!accepted)
    return false;
  panel->startMission();
  pause(driveMs);
  return true;
}

bool ScreenshotPrompter::askProceed(QWidget*, const QString& title, const QString& text,
                                    const QString& proceed) {
  std::fprintf(stderr, "bulldozer-studio: %s: %s [%s]\n", qPrintable(title), qPrintable(text),
               qPrintable(proceed));
  return true;
}

void ScreenshotPrompter::showError(QWidget*, const QString& title, const QString& text) {
  std::fprintf(stderr, "bulldozer-studio: %s: %s\n", qPrintable(title),
               qPrintable(QString(text).replace('\n', ' ')));
}

}  // namespace bd
