// SPDX-License-Identifier: MIT
// The GUI thread's handle on the robot link: a LinkSession living in its own worker QThread. Every
// call is posted to the worker's inbox and returns at once; the session's signals, emitted in the
// worker, are posted to the GUI thread's inbox and re-emitted there. The window never waits for the
// link.
#pragma once

#include <QObject>
#include <QString>
#include <vector>

#include "planner/link/messages.h"
#include "planner/link/mission_control.h"
#include "transport/link_config.h"
#include "transport/link_session.h"
#include "widgets/threading/thread_inbox.h"
#include "widgets/threading/worker_thread.h"

namespace bd {

class RobotLink : public QObject {
  Q_OBJECT

 public:
  explicit RobotLink(QObject* parent = nullptr);
  ~RobotLink() override;  // closes the link in the worker, then stops the worker

  // The latest the GUI thread has heard (the session's state is the worker's).
  LinkState state() const { return m_state; }
  const LinkStats& stats() const { return m_stats; }
  bool uploadBusy() const { return m_uploadBusy; }
  mav::MissionState missionState() const { return static_cast<mav::MissionState>(m_missionState); }
  const VehicleInfo& vehicle() const { return m_vehicle; }
  // The thread the session runs in (for tests: it is not the GUI thread).
  QThread* workerThread() { return m_thread.thread(); }

  // LinkSession::setSigning, from the next connectLink on: the key is copied into the worker's
  // task (a value; SigningKey wipes its copies) and never shown or logged.
  void setSigning(std::optional<mav::SigningKey> key, QString clockFile = {});
  void connectLink(const LinkConfig& config);
  void disconnectLink();
  void sendMission(std::vector<mav::MissionItemInt> items);
  void sendPath(PathUpload path);
  void setDatum(std::optional<GeoDatum> datum);
  void cancelUpload();
  void startMission();
  void restartMission();
  void resumeMission();
  void pauseMission();
  void continueMission();
  void stopMission();
  void emergencyStop();

 signals:  // the session's, on the GUI thread
  void stateChanged(bd::LinkState state, const QString& detail);
  void statsChanged(const bd::LinkStats& stats);
  void uploadProgress(int acknowledged, int total);
  void uploadFinished(bool ok, const QString& message);
  void actionFinished(int action, bool ok, const QString& message);
  void startNeedsChoice(const QString& question);
  void missionStateChanged(int state);
  void vehicleChanged(const bd::VehicleInfo& vehicle);
  void poseReceived(double x, double y, double theta);
  void missionCurrentChanged(int seq, int total);
  void itemReached(int seq);
  void statusText(int severity, const QString& text);
  void logLine(const QString& line);

 private:
  void queue(ThreadInbox::Task call) { m_thread.post(std::move(call)); }

  ThreadInbox m_inbox;  // the GUI thread's: the session's signals come here
  WorkerThread m_thread{QStringLiteral("robot link")};  // ends (destroyed) before m_inbox
  LinkSession* m_session;  // lives in m_thread, deleted there when it ends (closing the link)
  LinkState m_state = LinkState::Disconnected;
  LinkStats m_stats;
  bool m_uploadBusy = false;
  int m_missionState = 0;
  VehicleInfo m_vehicle;
};

}  // namespace bd
