// SPDX-License-Identifier: MIT
// The Robot dock: choose a link (a serial port at a baud rate, UDP host:port to listen on, or TCP
// host:port to connect to, e.g. ArduPilot SITL's 5760), connect, watch the link (state, heartbeat
// age, frames lost, bytes, bad CRC), send the path with a progress bar, drive the mission (Start,
// Pause, Continue, Stop, the always-visible Emergency stop) and read a bounded log of what went
// each way, and the document's robot (read-only: one robot, chosen in the Parameters panel). The
// panel is handed the link it drives (LinkApi): the window's RobotLink, whose session runs in a
// worker thread, or a test's.
// Emergency stop: Ctrl+Space, or the Pause key, from anywhere in the application while connected.
#pragma once

#include <QString>
#include <QWidget>
#include <utility>
#include <vector>

#include "planner/link/messages.h"
#include "planner/link/mission_control.h"
#include "planner/tracking/pose.h"
#include "transport/link_api.h"
#include "transport/link_config.h"
#include "widgets/common/retranslator.h"

class QAction;
class QButtonGroup;
class QComboBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QRadioButton;
class QToolButton;

namespace bd {

class RobotPanel : public QWidget {
  Q_OBJECT

 public:
  // `link` is not owned and must outlive the panel.
  explicit RobotPanel(LinkApi* link, QWidget* parent = nullptr);
  ~RobotPanel() override;

  // The link as the controls describe it; false (and `error`) for a malformed UDP or TCP address.
  bool linkConfig(LinkConfig* config, QString* error = nullptr) const;
  // Sets the controls (kind, device or host:port, baud) without connecting.
  void setLinkConfig(const LinkConfig& config);
  // The document's robot as the panel shows it, read-only ("Robot: Pioneer 3-DX, radius ...").
  // The Parameters panel's Robot selector chooses it; Change... asks for it (changeRobotRequested).
  void setRobotDescription(const QString& description);
  QString robotText() const;

  LinkState state() const;
  bool isConnected() const;  // anything but Disconnected
  bool isOnline() const { return state() == LinkState::Online; }
  bool uploadBusy() const;
  LinkApi* link() const { return m_link; }
  // Emergency stop: enabled whenever connected; the window puts it on its toolbar too.
  QAction* emergencyStopAction() const { return m_emergencyAction; }
  // What the panel shows, for tests and the status bar.
  QString stateText() const;
  QString errorText() const;
  QString logText() const;

  // Uploads the window's path, encoded for the vehicle's autopilot by the link; Send path asks for
  // it (sendRequested). false (and a problem shown) when no robot is online or an upload runs.
  bool sendPath(PathUpload path);
  // Items as they are (local frame): tests and the generic vehicle.
  bool sendMission(std::vector<mav::MissionItemInt> items);
  // The mission's state as the link's mission control has it, and what the panel shows of it.
  mav::MissionState missionState() const;
  QString missionText() const;
  QString vehicleText() const;
  // What the upload bar says ("6 / 6 acknowledged", or that no path was sent to this robot).
  QString uploadText() const;
  QString currentText() const;  // "Current waypoint: 3 of 12", or "No mission running"
  // A line in the log and, for a problem, in the panel's error line and the status bar.
  void note(const QString& line);
  void showProblem(const QString& text);
  // The map changed: the upload shown and the current waypoint belonged to the old one.
  void forgetMission();

 public slots:
  void connectLink();  // with the controls' settings
  void connectTo(const LinkConfig& config);
  // The MAVLink 2 signing key file the next connection signs with and checks against (a file of
  // `bulldozer key new`); empty: unsigned. Only the path is kept, never the key's text.
  void setSigningKeyFile(const QString& path);
  void disconnectLink();
  void refreshPorts();
  void cancelUpload();
  void startMission();    // after a stop, an e-stop or the end: asks (startNeedsChoice)
  void resumeMission();   // from the current waypoint
  void restartMission();  // from waypoint 1, asked for explicitly
  void pauseMission();
  void continueMission();
  void stopMission();
  void emergencyStop();

 signals:
  void sendRequested();  // Send path: the window checks and converts its path, then sendMission()
  void linkStateChanged(bd::LinkState state);
  void poseChanged(const bd::Pose2& world);
  void missionCurrentChanged(int seq);
  void missionStarted();  // the vehicle drives a mission from its first waypoint: a new trail
  void uploadFinished(bool ok, const QString& message);
  void actionFinished(int action, bool ok, const QString& message);  // action: mav::Action
  // Start after a stop, an emergency stop or the end: the window asks the user (resume, re-plan
  // from the robot's pose, or drive again from waypoint 1).
  void startNeedsChoice(const QString& question);
  void changeRobotRequested();        // Change...: the window shows the Parameters' Robot selector
  void problem(const QString& text);  // upload failed, link lost, ...: for the status bar

 protected:
  void changeEvent(QEvent* event) override;

 private:
  Retranslator m_texts;  // the texts that follow the language
  QWidget* makeLinkBox();
  QWidget* makeStatusBox();
  QWidget* makeMissionBox();
  void wireLink();
  void onStateChanged(LinkState state, const QString& detail);
  void showState();    // m_shownState and its detail, in the language of the moment
  void showCurrent();  // the mission's current waypoint
  void onStatsChanged(const LinkStats& stats);
  void onUploadProgress(int acknowledged, int total);
  void onUploadFinished(bool ok, const QString& message);
  void onActionFinished(int action, bool ok, const QString& message);
  void request(mav::Action action);
  bool readyToSend(int total);
  void showMission();
  void showVehicle(const VehicleInfo& vehicle);
  void clearStale();  // on disconnect: nothing of the old link stays on show
  void showUpload();  // m_upload, in the language of the moment
  void updateEnabled();

  LinkApi* m_link;
  QRadioButton* m_serial = nullptr;
  QRadioButton* m_udp = nullptr;
  QRadioButton* m_tcp = nullptr;
  QComboBox* m_port = nullptr;
  QToolButton* m_refresh = nullptr;
  QComboBox* m_baud = nullptr;
  QLineEdit* m_address = nullptr;     // UDP: host:port this workstation listens on
  QLineEdit* m_tcpAddress = nullptr;  // TCP: host:port it connects to
  QLineEdit* m_signingKey = nullptr;  // the signing key file (empty: an unsigned link)
  QToolButton* m_chooseKey = nullptr;
  QLabel* m_robot = nullptr;
  QPushButton* m_changeRobot = nullptr;
  QPushButton* m_connect = nullptr;
  QPushButton* m_disconnect = nullptr;
  QLabel* m_state = nullptr;
  QLabel* m_heartbeat = nullptr;
  QLabel* m_framesLost = nullptr;
  QLabel* m_bytes = nullptr;
  QLabel* m_badCrc = nullptr;
  QLabel* m_rejected = nullptr;  // frames the signing policy dropped
  QLabel* m_error = nullptr;
  QPushButton* m_send = nullptr;
  QProgressBar* m_progress = nullptr;
  QLabel* m_uploadText = nullptr;  // "6 / 6 acknowledged" under the bar
  QPushButton* m_cancel = nullptr;
  QPushButton* m_start = nullptr;
  QPushButton* m_pause = nullptr;
  QPushButton* m_continue = nullptr;
  QPushButton* m_stop = nullptr;
  QToolButton* m_emergency = nullptr;
  QAction* m_emergencyAction = nullptr;
  QLabel* m_current = nullptr;
  QPlainTextEdit* m_log = nullptr;
  LinkState m_shownState = LinkState::Disconnected;
  QString m_stateDetail;
  std::pair<int, int> m_currentItem{0, 0};  // the current waypoint and the count (0: none)
  // The upload shown: waypoints acknowledged and the count (0: none sent to this vehicle session).
  std::pair<int, int> m_upload{0, 0};
  QLabel* m_mission = nullptr;
  QLabel* m_vehicle = nullptr;
};

}  // namespace bd
