// SPDX-License-Identifier: MIT
// RobotPanel: the mission: sending a path or items (one upload at a time, to a robot online), the
// upload's progress and end, the robot actions (Start, Resume, Pause, Continue, Stop, Emergency
// stop) with their results in the log, and the mission's and the vehicle's state.
#include <QAction>
#include <QLabel>
#include <QProgressBar>
#include <algorithm>

#include "widgets/robot/robot_panel.h"

namespace bd {

// ---- mission -------------------------------------------------------------------------------

bool RobotPanel::sendPath(PathUpload path) {
  if (!readyToSend(static_cast<int>(path.worldPath.size())))
    return false;
  m_link->sendPath(std::move(path));
  updateEnabled();
  return true;
}

bool RobotPanel::sendMission(std::vector<mav::MissionItemInt> items) {
  if (!readyToSend(static_cast<int>(items.size())))
    return false;
  m_link->sendMission(std::move(items));
  updateEnabled();
  return true;
}

// A robot online and no upload running: the progress bar is set for `total` waypoints.
bool RobotPanel::readyToSend(int total) {
  if (!isOnline()) {
    showProblem(tr("Not sent: no robot online. Connect first."));
    return false;
  }
  if (uploadBusy()) {
    showProblem(tr("Not sent: an upload is still running."));
    return false;
  }
  m_error->hide();
  m_upload = {0, total};
  showUpload();
  note(tr("Sending a path of %1 waypoints").arg(total));
  return true;
}

void RobotPanel::onUploadProgress(int acknowledged, int total) {
  m_upload = {acknowledged, total};
  showUpload();
}

void RobotPanel::onUploadFinished(bool ok, const QString& message) {
  if (ok) {
    m_upload.first = m_upload.second;
    showUpload();
    note(tr("The robot holds the path: %1").arg(message));
  } else if (m_link->vehicle().autopilot == QLatin1String("ardupilot")) {
    // ArduPilot stores items as they come: the message says what became of its mission.
    showProblem(tr("Upload failed: %1").arg(message));
  } else {
    showProblem(tr("Upload failed: %1. The robot keeps its previous path.").arg(message));
  }
  updateEnabled();
  emit uploadFinished(ok, message);
}

void RobotPanel::cancelUpload() {
  m_link->cancelUpload();
}

static QString actionText(mav::Action action) {
  switch (action) {
    case mav::Action::Upload: return RobotPanel::tr("Send");
    case mav::Action::Start: return RobotPanel::tr("Start");
    case mav::Action::Resume: return RobotPanel::tr("Resume");
    case mav::Action::Pause: return RobotPanel::tr("Pause");
    case mav::Action::Continue: return RobotPanel::tr("Continue");
    case mav::Action::Stop: return RobotPanel::tr("Stop");
    case mav::Action::EmergencyStop: return RobotPanel::tr("Emergency stop");
  }
  return {};
}

void RobotPanel::request(mav::Action action) {
  note(tr("%1 requested").arg(actionText(action)));
}

void RobotPanel::startMission() {
  request(mav::Action::Start);
  m_link->startMission();
}

void RobotPanel::resumeMission() {
  request(mav::Action::Resume);
  m_link->resumeMission();
}

void RobotPanel::restartMission() {
  request(mav::Action::Start);
  m_link->restartMission();
}

void RobotPanel::pauseMission() {
  request(mav::Action::Pause);
  m_link->pauseMission();
}

void RobotPanel::continueMission() {
  request(mav::Action::Continue);
  m_link->continueMission();
}

void RobotPanel::stopMission() {
  request(mav::Action::Stop);
  m_link->stopMission();
}

void RobotPanel::emergencyStop() {
  if (!isConnected())
    return;
  request(mav::Action::EmergencyStop);
  m_link->emergencyStop();
}

void RobotPanel::onActionFinished(int action, bool ok, const QString& message) {
  const auto a = static_cast<mav::Action>(action);
  if (ok)
    note(tr("%1 done: %2").arg(actionText(a), message));
  else if (a == mav::Action::Start && missionState() != mav::MissionState::Ready &&
           message.contains(QLatin1Char('?')))
    note(tr("%1: %2").arg(actionText(a), message));  // the question: the window asks it
  else
    showProblem(tr("%1 failed: %2").arg(actionText(a), message));
  if (ok && a == mav::Action::Start)
    emit missionStarted();
  updateEnabled();
  emit actionFinished(action, ok, message);
}

mav::MissionState RobotPanel::missionState() const {
  return m_link->missionState();
}

QString RobotPanel::missionText() const {
  return m_mission->text();
}

QString RobotPanel::vehicleText() const {
  return m_vehicle->text();
}

void RobotPanel::showMission() {
  using S = mav::MissionState;
  QString text;
  switch (missionState()) {
    case S::Idle: text = tr("No mission"); break;
    case S::Uploading: text = tr("Uploading"); break;
    case S::Ready: text = tr("Ready: press Start"); break;
    case S::Running: text = tr("Running"); break;
    case S::Paused: text = tr("Paused"); break;
    case S::Holding: text = tr("Holding (stopped)"); break;
    case S::EStopped: text = tr("Emergency-stopped"); break;
    case S::Done: text = tr("Done"); break;
    case S::LinkLost: text = tr("Link lost"); break;
  }
  m_mission->setText(isConnected() ? text : tr("Not connected"));
}

void RobotPanel::showVehicle(const VehicleInfo& v) {
  if (v.autopilot.isEmpty()) {
    m_vehicle->setText(tr("none"));
    m_vehicle->setStyleSheet(QString());
    return;
  }
  const QString name = v.autopilot == QLatin1String("ardupilot") ? QStringLiteral("ArduPilot")
                       : v.autopilot == QLatin1String("px4")     ? QStringLiteral("PX4")
                                                                 : tr("generic");
  QString text = tr("%1, %2, %3").arg(name, v.armed ? tr("armed") : tr("disarmed"), v.mode);
  if (v.failsafe)
    text += tr(": FAILSAFE");
  m_vehicle->setText(text);
  m_vehicle->setStyleSheet(v.failsafe ? QStringLiteral("color: #b71c1c; font-weight: bold;")
                                      : QString());
}

}  // namespace bd
