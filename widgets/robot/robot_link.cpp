// SPDX-License-Identifier: MIT
#include "widgets/robot/robot_link.h"

#include <functional>
#include <utility>

namespace bd {

RobotLink::RobotLink(QObject* parent) : LinkApi(parent), m_session(new LinkSession) {
  m_thread.adopt(m_session);
  LinkApi* session = m_session;  // the signals are LinkApi's
  m_inbox.relay(session, &LinkApi::stateChanged, [this](LinkState state, const QString& d) {
    m_state = state;
    if (state == LinkState::Disconnected || state == LinkState::Lost)
      m_uploadBusy = false;
    emit stateChanged(state, d);
  });
  m_inbox.relay(session, &LinkApi::statsChanged, [this](const LinkStats& stats) {
    m_stats = stats;
    emit statsChanged(stats);
  });
  m_inbox.relay(session, &LinkApi::uploadFinished, [this](bool ok, const QString& message) {
    m_uploadBusy = false;
    emit uploadFinished(ok, message);
  });
  // The others are passed on as they are.
  m_inbox.relay(session, &LinkApi::uploadProgress,
                std::bind_front(&LinkApi::uploadProgress, this));
  m_inbox.relay(session, &LinkApi::missionStateChanged, [this](int state) {
    m_missionState = state;
    emit missionStateChanged(state);
  });
  m_inbox.relay(session, &LinkApi::vehicleChanged, [this](const VehicleInfo& vehicle) {
    m_vehicle = vehicle;
    emit vehicleChanged(vehicle);
  });
  m_inbox.relay(session, &LinkApi::actionFinished,
                std::bind_front(&LinkApi::actionFinished, this));
  m_inbox.relay(session, &LinkApi::startNeedsChoice,
                std::bind_front(&LinkApi::startNeedsChoice, this));
  m_inbox.relay(session, &LinkApi::poseReceived,
                std::bind_front(&LinkApi::poseReceived, this));
  m_inbox.relay(session, &LinkApi::missionCurrentChanged,
                std::bind_front(&LinkApi::missionCurrentChanged, this));
  m_inbox.relay(session, &LinkApi::itemReached,
                std::bind_front(&LinkApi::itemReached, this));
  m_inbox.relay(session, &LinkApi::statusText, std::bind_front(&LinkApi::statusText, this));
  m_inbox.relay(session, &LinkApi::logLine, std::bind_front(&LinkApi::logLine, this));
}

// The session closes its transport in its destructor, which runs in the worker as m_thread ends.
RobotLink::~RobotLink() = default;

void RobotLink::setSigning(const std::optional<mav::SigningKey>& key, const QString& clockFile) {
  queue([s = m_session, key, clockFile] {
    s->setSigning(key, clockFile);
  });
}

void RobotLink::connectLink(const LinkConfig& config) {
  queue([s = m_session, config] { s->connectLink(config); });
}

void RobotLink::disconnectLink() {
  queue([s = m_session] { s->disconnectLink(); });
}

void RobotLink::sendMission(const std::vector<mav::MissionItemInt>& items) {
  m_uploadBusy = true;
  queue([s = m_session, items] { s->sendMission(items); });
}

void RobotLink::sendPath(const PathUpload& path) {
  m_uploadBusy = true;
  queue([s = m_session, path] { s->sendPath(path); });
}

void RobotLink::setDatum(const std::optional<GeoDatum>& datum) {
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
