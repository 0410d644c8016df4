// SPDX-License-Identifier: MIT
// The GUI thread's handle on the robot link (LinkApi): a LinkSession living in its own worker
// QThread. Every call is posted to the worker's inbox and returns at once; the session's signals,
// emitted in the worker, are posted to the GUI thread's inbox and re-emitted there. The window
// never waits for the link.
#pragma once

#include <QObject>
#include <QString>
#include <vector>

#include "transport/link_session.h"
#include "widgets/threading/thread_inbox.h"
#include "widgets/threading/worker_thread.h"

namespace bd {

class RobotLink : public LinkApi {
  Q_OBJECT

 public:
  explicit RobotLink(QObject* parent = nullptr);
  ~RobotLink() override;  // closes the link in the worker, then stops the worker

  // The latest the GUI thread has heard (the session's state is the worker's).
  LinkState state() const override { return m_state; }
  LinkStats stats() const override { return m_stats; }
  bool uploadBusy() const override { return m_uploadBusy; }
  mav::MissionState missionState() const override {
    return static_cast<mav::MissionState>(m_missionState);
  }
  VehicleInfo vehicle() const override { return m_vehicle; }
  // The thread the session runs in (for tests: it is not the GUI thread).
  QThread* workerThread() { return m_thread.thread(); }

  // Each call is posted to the session in the worker (arguments copied: a SigningKey wipes its
  // copies, and is never shown or logged).
  void setSigning(const std::optional<mav::SigningKey>& key, const QString& clockFile = {}) override;
  void connectLink(const LinkConfig& config) override;
  void disconnectLink() override;
  void sendMission(const std::vector<mav::MissionItemInt>& items) override;
  void sendPath(const PathUpload& path) override;
  void setDatum(const std::optional<GeoDatum>& datum) override;
  void cancelUpload() override;
  void startMission() override;
  void restartMission() override;
  void resumeMission() override;
  void pauseMission() override;
  void continueMission() override;
  void stopMission() override;
  void emergencyStop() override;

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
