// SPDX-License-Identifier: MIT
// Issue #24: the Robot panel is handed its link (LinkApi) and drives any: here a fake that records
// the calls and answers as a robot would, in the GUI thread, without a transport or a worker.
#include <gtest/gtest.h>

#include <QAction>
#include <QPushButton>
#include <QStringList>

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

}  // namespace
}  // namespace bd
