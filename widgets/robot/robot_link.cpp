// SPDX-License-Identifier: MIT
#include "widgets/robot/robot_link.h"

#include <functional>
#include <utility>

namespace bd {

RobotLink::RobotLink(QObject* parent) : QObject(parent), m_session(new LinkSession) {
  m_thread.adopt(m_session);
  m_inbox.relay(m_session, &LinkSession::stateChanged, [this](LinkState state, const QString& d) {
    m_state = state;
    if (state == LinkState::Disconnected || state == LinkState::Lost)
      m_uploadBusy = false;
    emit stateChanged(state, d);
  });
  m_inbox.relay(m_session, &LinkSession::statsChanged, [this](const LinkStats& stats) {
    m_stats = stats;
    emit statsChanged(stats);
  });
  m_inbox.relay(m_session, &LinkSession::uploadFinished, [this](bool ok, const QString& message) {
    m_uploadBusy = false;
    emit uploadFinished(ok, message);
  });
  // The others are passed on as they are.
  m_inbox.relay(m_session, &LinkSession::uploadProgress,
                std::bind_front(&RobotLink::uploadProgress, this));
  m_inbox.relay(m_session, &LinkSession::missionStateChanged, [this](int state) {
    m_missionState = state;
    emit missionStateChanged(state);
  });
  m_inbox.relay(m_session, &LinkSession::vehicleChanged, [this](const VehicleInfo& vehicle) {
    m_vehicle = vehicle;
    emit vehicleChanged(vehicle);
  });
  m_inbox.relay(m_session, &LinkSession::actionFinished,
                std::bind_front(&RobotLink::actionFinished, this));
  m_inbox.relay(m_session, &LinkSession::startNeedsChoice,
                std::bind_front(&RobotLink::startNeedsChoice, this));
  m_inbox.relay(m_session, &LinkSession::poseReceived,
                std::bind_front(&RobotLink::poseReceived, this));
  m_inbox.relay(m_session, &LinkSession::missionCurrentChanged,
                std::bind_front(&RobotLink::missionCurrentChanged, this));
  m_inbox.relay(m_session, &LinkSession::itemReached,
                std::bind_front(&RobotLink::itemReached, this));
  m_inbox.relay(m_session, &LinkSession::statusText, std::bind_front(&RobotLink::statusText, this));
  m_inbox.relay(m_session, &LinkSession::logLine, std::bind_front(&RobotLink::logLine, this));
}

// The session closes its transport in its destructor, which runs in the worker as m_thread ends.
RobotLink::~RobotLink() = default;

void RobotLink::setSigning(std::optional<mav::SigningKey> key, QString clockFile) {
  queue([s = m_session, key = std::move(key), clockFile = std::move(clockFile)] {
    s->setSigning(key, clockFile);
  });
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

void RobotLink::sendPath(PathUpload path) {
  m_uploadBusy = true;
  queue([s = m_session, path = std::move(path)] { s->sendPath(path); });
}

void RobotLink::setDatum(std::optional<GeoDatum> datum) {
  queue([s = m_session, datum] { s->setDatum(datum); });
}

void RobotLink::cancelUpload() {
  queue([s = m_session] { s->cancelUpload(); });
}

void RobotLink::startMission() {
  queue([s = m_session] { s->startMission(); });
}

void RobotLink::restartMission() {
  queue([s = m_session] { s->restartMission(); });
}

void RobotLink::resumeMission() {
  queue([s = m_session] { s->resumeMission(); });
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
