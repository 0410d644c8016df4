// SPDX-License-Identifier: MIT
#include "widgets/robot/robot_link.h"

#include <QThread>
#include <utility>

namespace bd {

RobotLink::RobotLink(QObject* parent)
    : QObject(parent), m_thread(new QThread(this)), m_session(new LinkSession) {
  m_thread->setObjectName(QStringLiteral("robot link"));
  m_session->moveToThread(m_thread);
  connect(m_thread, &QThread::finished, m_session, &QObject::deleteLater);
  // Signal to signal across threads: queued, delivered on this (the GUI) thread.
  connect(m_session, &LinkSession::stateChanged, this, [this](LinkState state, const QString& d) {
    m_state = state;
    if (state == LinkState::Disconnected || state == LinkState::Lost)
      m_uploadBusy = false;
    emit stateChanged(state, d);
  });
  connect(m_session, &LinkSession::statsChanged, this, [this](const LinkStats& stats) {
    m_stats = stats;
    emit statsChanged(stats);
  });
  connect(m_session, &LinkSession::uploadProgress, this, &RobotLink::uploadProgress);
  connect(m_session, &LinkSession::uploadFinished, this, [this](bool ok, const QString& message) {
    m_uploadBusy = false;
    emit uploadFinished(ok, message);
  });
  connect(m_session, &LinkSession::commandFinished, this, &RobotLink::commandFinished);
  connect(m_session, &LinkSession::poseReceived, this, &RobotLink::poseReceived);
  connect(m_session, &LinkSession::missionCurrentChanged, this, &RobotLink::missionCurrentChanged);
  connect(m_session, &LinkSession::itemReached, this, &RobotLink::itemReached);
  connect(m_session, &LinkSession::statusText, this, &RobotLink::statusText);
  connect(m_session, &LinkSession::logLine, this, &RobotLink::logLine);
  m_thread->start();
}

RobotLink::~RobotLink() {
  // The session closes its transport in its destructor, which runs in the worker on `finished`.
  m_thread->quit();
  m_thread->wait();
}

template <typename F>
void RobotLink::queue(F&& call) {
  QMetaObject::invokeMethod(m_session, std::forward<F>(call), Qt::QueuedConnection);
}

void RobotLink::connectLink(const LinkConfig& config) {
  queue([s = m_session, config] { s->connectLink(config); });
}

void RobotLink::disconnectLink() {
  queue([s = m_session] { s->disconnectLink(); });
}

void RobotLink::sendMission(std::vector<mav::MissionItemInt> items) {
  m_uploadBusy = true;
  queue([s = m_session, items = std::move(items)] { s->sendMission(items); });
}

void RobotLink::cancelUpload() {
  queue([s = m_session] { s->cancelUpload(); });
}

void RobotLink::startMission() {
  queue([s = m_session] { s->startMission(); });
}

void RobotLink::pauseMission() {
  queue([s = m_session] { s->pauseMission(); });
}

void RobotLink::continueMission() {
  queue([s = m_session] { s->continueMission(); });
}

void RobotLink::stopMission() {
  queue([s = m_session] { s->stopMission(); });
}

void RobotLink::emergencyStop() {
  queue([s = m_session] { s->emergencyStop(); });
}

}  // namespace bd
