// SPDX-License-Identifier: MIT
#include "widgets/robot/robot_link.h"

#include <QThread>
#include <utility>

namespace bd {

template <typename... Args, typename Slot>
void RobotLink::relay(void (LinkSession::*signal)(Args...), Slot slot) {
  // Direct: the lambda runs in the worker as the session emits, and posts a copy of the arguments.
  connect(
      m_session, signal, m_session,
      [this, slot](Args... args) {
        m_inbox.post([slot, ... copies = std::decay_t<Args>(args)] { slot(copies...); });
      },
      Qt::DirectConnection);
}

RobotLink::RobotLink(QObject* parent)
    : QObject(parent),
      m_thread(new QThread(this)),
      m_session(new LinkSession),
      m_sessionInbox(new ThreadInbox(m_session)) {
  m_thread->setObjectName(QStringLiteral("robot link"));
  m_session->moveToThread(m_thread);
  connect(m_thread, &QThread::finished, m_session, &QObject::deleteLater);
  relay(&LinkSession::stateChanged, [this](LinkState state, const QString& d) {
    m_state = state;
    if (state == LinkState::Disconnected || state == LinkState::Lost)
      m_uploadBusy = false;
    emit stateChanged(state, d);
  });
  relay(&LinkSession::statsChanged, [this](const LinkStats& stats) {
    m_stats = stats;
    emit statsChanged(stats);
  });
  relay(&LinkSession::uploadProgress,
        [this](int done, int total) { emit uploadProgress(done, total); });
  relay(&LinkSession::uploadFinished, [this](bool ok, const QString& message) {
    m_uploadBusy = false;
    emit uploadFinished(ok, message);
  });
  relay(&LinkSession::commandFinished, [this](int command, int result, const QString& message) {
    emit commandFinished(command, result, message);
  });
  relay(&LinkSession::poseReceived,
        [this](double x, double y, double theta) { emit poseReceived(x, y, theta); });
  relay(&LinkSession::missionCurrentChanged,
        [this](int seq, int total) { emit missionCurrentChanged(seq, total); });
  relay(&LinkSession::itemReached, [this](int seq) { emit itemReached(seq); });
  relay(&LinkSession::statusText,
        [this](int severity, const QString& text) { emit statusText(severity, text); });
  relay(&LinkSession::logLine, [this](const QString& line) { emit logLine(line); });
  m_thread->start();
}

RobotLink::~RobotLink() {
  // The session closes its transport in its destructor, which runs in the worker on `finished`.
  m_thread->quit();
  m_thread->wait();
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
