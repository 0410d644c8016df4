// SPDX-License-Identifier: MIT
// Issue #24: the Robot panel is handed its link (LinkApi) and drives any: here a fake that records
// the calls and answers as a robot would, in the GUI thread, without a transport or a worker.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QImage>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QStringList>
#include <QTextBlock>
#include <QTextLayout>

#include "transport/link_api.h"
#include "widgets/robot/robot_panel.h"

namespace bd {
namespace {

class FakeLink : public LinkApi {
 public:
  LinkState state() const override { return m_state; }
  LinkStats stats() const override { return {}; }
  bool uploadBusy() const override { return m_busy; }
  mav::MissionState missionState() const override { return m_mission; }
  VehicleInfo vehicle() const override { return {}; }

  void setSigning(const std::optional<mav::SigningKey>& key, const QString&) override {
    calls << (key ? QStringLiteral("setSigning(key)") : QStringLiteral("setSigning(none)"));
  }
  void connectLink(const LinkConfig&) override { calls << QStringLiteral("connectLink"); }
  void disconnectLink() override { calls << QStringLiteral("disconnectLink"); }
  void sendPath(const PathUpload& path) override {
    calls << QStringLiteral("sendPath(%1)").arg(path.worldPath.size());
    m_busy = true;
  }
  void sendMission(const std::vector<mav::MissionItemInt>& items) override {
    calls << QStringLiteral("sendMission(%1)").arg(items.size());
    m_busy = true;
  }
  void setDatum(const std::optional<GeoDatum>&) override { calls << QStringLiteral("setDatum"); }
  void cancelUpload() override { calls << QStringLiteral("cancelUpload"); }
  void startMission() override { calls << QStringLiteral("startMission"); }
  void restartMission() override { calls << QStringLiteral("restartMission"); }
  void resumeMission() override { calls << QStringLiteral("resumeMission"); }
  void pauseMission() override { calls << QStringLiteral("pauseMission"); }
  void continueMission() override { calls << QStringLiteral("continueMission"); }
  void stopMission() override { calls << QStringLiteral("stopMission"); }
  void emergencyStop() override { calls << QStringLiteral("emergencyStop"); }

  // The robot's answers.
  void goOnline() {
    m_state = LinkState::Online;
    emit stateChanged(m_state, QStringLiteral("vehicle 1/1 (generic)"));
  }
  void finishUpload() {
    m_busy = false;
    m_mission = mav::MissionState::Ready;
    emit missionStateChanged(static_cast<int>(m_mission));
    emit uploadFinished(true, QStringLiteral("accepted"));
  }
  void loseVehicle() {  // no heartbeat for 3 s: it may be restarting
    m_state = LinkState::WaitingForVehicle;
    emit stateChanged(m_state, QString());
  }
  void close() {
    m_state = LinkState::Disconnected;
    m_mission = mav::MissionState::Idle;
    emit stateChanged(m_state, QString());
  }

  QStringList calls;

 private:
  LinkState m_state = LinkState::Disconnected;
  mav::MissionState m_mission = mav::MissionState::Idle;
  bool m_busy = false;
};

TEST(RobotPanelFakeLink, ThePanelDrivesTheLinkItIsHanded) {  // #24
  FakeLink link;
  RobotPanel panel(&link);
  auto button = [&](const char* name) {
    return panel.findChild<QPushButton*>(QString::fromLatin1(name));
  };
  EXPECT_EQ(panel.link(), &link);
  EXPECT_FALSE(panel.emergencyStopAction()->isEnabled());

  LinkConfig config;
  config.kind = LinkConfig::Kind::Udp;
  config.host = QStringLiteral("127.0.0.1");
  config.port = 14550;
  panel.connectTo(config);
  EXPECT_EQ(link.calls, (QStringList{"setSigning(none)", "connectLink"}));
  link.goOnline();
  EXPECT_TRUE(panel.isOnline());
  EXPECT_TRUE(panel.stateText().startsWith(QStringLiteral("Online")));
  EXPECT_TRUE(button("sendPath")->isEnabled());
  EXPECT_TRUE(panel.emergencyStopAction()->isEnabled());

  link.calls.clear();
  ASSERT_TRUE(panel.sendMission(std::vector<mav::MissionItemInt>(3)));
  EXPECT_EQ(link.calls, (QStringList{"sendMission(3)"}));
  EXPECT_FALSE(panel.sendMission(std::vector<mav::MissionItemInt>(2)));  // one upload at a time
  EXPECT_TRUE(panel.errorText().contains(QStringLiteral("still running")));
  link.finishUpload();
  EXPECT_TRUE(button("startMission")->isEnabled());

  link.calls.clear();
  button("startMission")->click();
  panel.emergencyStopAction()->trigger();
  panel.disconnectLink();
  EXPECT_EQ(link.calls, (QStringList{"startMission", "emergencyStop", "disconnectLink"}));
}

// An online robot that sent counters, a problem, acknowledged a path and drives its second
// waypoint: what the panel shows of it, for the tests below.
void driveAPath(FakeLink& link, RobotPanel& panel) {
  LinkConfig config;
  config.kind = LinkConfig::Kind::Udp;
  config.host = QStringLiteral("127.0.0.1");
  config.port = 14550;
  panel.connectTo(config);
  link.goOnline();
  LinkStats stats;
  stats.heartbeatAge = 0.4;
  stats.framesLost = 3;
  stats.badCrc = 2;
  stats.unsignedDropped = 5;
  emit link.statsChanged(stats);
  ASSERT_TRUE(panel.sendMission(std::vector<mav::MissionItemInt>(3)));
  emit link.uploadProgress(3, 3);
  link.finishUpload();
  emit link.missionCurrentChanged(1, 3);
  emit link.statusText(mav::MAV_SEVERITY_ERROR, QStringLiteral("PreArm: battery low"));
}

QString labelText(const RobotPanel& panel, const char* name) {
  auto* label = panel.findChild<QLabel*>(QString::fromLatin1(name));
  return label ? label->text() : QStringLiteral("(no label %1)").arg(QString::fromLatin1(name));
}

// Issue #26: a disconnected panel shows nothing of the old link: no heartbeat age, frames lost or
// last error, no "3 / 3 acknowledged", no current waypoint; not even from the counters the
// worker sends after the disconnect.
TEST(RobotPanelFakeLink, ThePanelClearsOnDisconnect) {
  FakeLink link;
  RobotPanel panel(&link);
  driveAPath(link, panel);
  ASSERT_EQ(labelText(panel, "heartbeatAge"), QStringLiteral("0.4 s ago"));
  ASSERT_EQ(labelText(panel, "framesLost"), QStringLiteral("3"));
  ASSERT_TRUE(panel.errorText().contains(QStringLiteral("battery low")));
  ASSERT_EQ(panel.uploadText(), QStringLiteral("3 / 3 acknowledged"));
  ASSERT_EQ(panel.currentText(), QStringLiteral("Current waypoint: 2 of 3"));

  link.close();
  LinkStats late;  // the worker's last counters, queued before it heard of the disconnect
  late.heartbeatAge = 0.6;
  late.framesLost = 4;
  emit link.statsChanged(late);
  for (const char* name : {"heartbeatAge", "framesLost", "bytesInOut", "badCrc", "rejectedFrames"})
    EXPECT_EQ(labelText(panel, name), QStringLiteral("-")) << name;
  EXPECT_EQ(panel.errorText(), QString());
  EXPECT_EQ(panel.uploadText(), QStringLiteral("No path sent"));
  EXPECT_EQ(panel.currentText(), QStringLiteral("No mission running"));
  EXPECT_EQ(panel.missionText(), QStringLiteral("Not connected"));
  EXPECT_EQ(panel.vehicleText(), QStringLiteral("none"));
}

// Issue #26: "3 / 3 acknowledged" is what the vehicle heard in its session; when its heartbeat
// stops (a restart) or the map changes, the panel no longer claims it.
TEST(RobotPanelFakeLink, TheAcknowledgedUploadEndsWithTheVehiclesSessionAndTheMap) {
  FakeLink link;
  RobotPanel panel(&link);
  driveAPath(link, panel);
  ASSERT_EQ(panel.uploadText(), QStringLiteral("3 / 3 acknowledged"));
  link.loseVehicle();
  EXPECT_EQ(panel.uploadText(), QStringLiteral("No path sent"));

  link.goOnline();
  ASSERT_TRUE(panel.sendMission(std::vector<mav::MissionItemInt>(2)));
  emit link.uploadProgress(2, 2);
  link.finishUpload();
  emit link.missionCurrentChanged(0, 2);
  ASSERT_EQ(panel.uploadText(), QStringLiteral("2 / 2 acknowledged"));
  panel.forgetMission();  // the window's answer to another map
  EXPECT_EQ(panel.uploadText(), QStringLiteral("No path sent"));
  EXPECT_EQ(panel.currentText(), QStringLiteral("No mission running"));
}

// The first and the last column of `image` that differ from its corner's colour, in the rows
// [top, bottom).
std::pair<int, int> inkColumns(const QImage& image, int top, int bottom) {
  const QRgb background = image.pixel(image.width() - 1, image.height() - 1);
  int first = image.width(), last = -1;
  for (int y = top; y < std::min(bottom, image.height()); ++y)
    for (int x = 0; x < image.width(); ++x)
      if (image.pixel(x, y) != background) {
        first = std::min(first, x);
        last = std::max(last, x);
      }
  return {first, last};
}

// Issue #26: the log does not cut lines (a long frame wraps) and the link's English lines read
// left to right, from the left edge, in Arabic too.
TEST(RobotPanelFakeLink, TheLogWrapsLongLinesAndKeepsEnglishLeftToRightInArabic) {
  FakeLink link;
  RobotPanel panel(&link);
  panel.setLayoutDirection(Qt::RightToLeft);  // as in Arabic
  panel.resize(360, 900);
  panel.show();
  auto* log = panel.findChild<QPlainTextEdit*>(QStringLiteral("robotLog"));
  ASSERT_NE(log, nullptr);
  EXPECT_GE(log->height(), 8 * log->fontMetrics().height()) << "room for eight lines at least";
  const QString frame = QStringLiteral(
      "-> MISSION_ITEM_INT seq=11 frame=GLOBAL_RELATIVE_ALT_INT command=16 x=473977418 "
      "y=85455939 z=0.000 autocontinue=1");
  emit link.logLine(frame);
  QApplication::processEvents();

  const QTextBlock block = log->document()->firstBlock();
  ASSERT_TRUE(block.text().endsWith(frame));
  ASSERT_NE(block.layout(), nullptr);
  EXPECT_GT(block.layout()->lineCount(), 1) << "the long line must wrap, not run off the edge";
  EXPECT_FALSE(block.layout()->textOption().textDirection() == Qt::RightToLeft);
  const QImage shot = log->viewport()->grab().toImage();
  const int lineHeight = log->fontMetrics().height();
  const auto [first, last] = inkColumns(shot, 0, lineHeight);
  ASSERT_GE(last, 0) << "the log drew nothing";
  EXPECT_LT(first, 12) << "an English line starts at the left edge";
  EXPECT_GT(last, shot.width() / 2) << "and fills the line it wraps from";
}

}  // namespace
}  // namespace bd
