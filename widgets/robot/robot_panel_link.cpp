// SPDX-License-Identifier: MIT
// RobotPanel: the link it is handed: the link's configuration from the controls, connecting and
// disconnecting (with the signing key file), what the panel shows of the link's state and
// counters, and which controls are enabled.
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QRadioButton>
#include <QScrollBar>
#include <QTime>
#include <QToolButton>
#include <algorithm>
#include <utility>

#include "transport/link_signing.h"
#include "transport/serial_transport.h"
#include "widgets/robot/robot_panel.h"

namespace bd {

void RobotPanel::wireLink() {
  connect(m_link, &LinkApi::stateChanged, this, &RobotPanel::onStateChanged);
  connect(m_link, &LinkApi::statsChanged, this, &RobotPanel::onStatsChanged);
  connect(m_link, &LinkApi::uploadProgress, this, &RobotPanel::onUploadProgress);
  connect(m_link, &LinkApi::uploadFinished, this, &RobotPanel::onUploadFinished);
  connect(m_link, &LinkApi::actionFinished, this, &RobotPanel::onActionFinished);
  connect(m_link, &LinkApi::startNeedsChoice, this, &RobotPanel::startNeedsChoice);
  connect(m_link, &LinkApi::missionStateChanged, this, [this] {
    showMission();
    updateEnabled();
  });
  connect(m_link, &LinkApi::vehicleChanged, this, &RobotPanel::showVehicle);
  connect(m_link, &LinkApi::logLine, this, &RobotPanel::note);
  connect(m_link, &LinkApi::poseReceived, this, [this](double x, double y, double theta) {
    emit poseChanged(Pose2{x, y, theta});
  });
  connect(m_link, &LinkApi::missionCurrentChanged, this, [this](int seq, int total) {
    m_currentItem = {seq, total};
    showCurrent();
    emit missionCurrentChanged(seq);
  });
  connect(m_link, &LinkApi::itemReached, this,
          [this](int seq) { note(tr("Waypoint %1 reached").arg(seq + 1)); });
  connect(m_link, &LinkApi::statusText, this, [this](int severity, const QString& text) {
    if (severity <= mav::MAV_SEVERITY_ERROR)
      showProblem(tr("The robot says: %1").arg(text));
    else
      note(tr("The robot says: %1").arg(text));
  });
}

// ---- configuration -------------------------------------------------------------------------

bool RobotPanel::linkConfig(LinkConfig* config, QString* error) const {
  LinkConfig c;
  if (m_serial->isChecked()) {
    c.kind = LinkConfig::Kind::Serial;
    const int index = m_port->findText(m_port->currentText());
    c.device = index >= 0 && m_port->itemData(index).isValid() ? m_port->itemData(index).toString()
                                                               : m_port->currentText().trimmed();
    c.baud = m_baud->currentData().toInt();
    if (c.device.isEmpty()) {
      if (error)
        *error = tr("Choose a serial port.");
      return false;
    }
  } else {
    const bool udp = m_udp->isChecked();
    c.kind = udp ? LinkConfig::Kind::Udp : LinkConfig::Kind::Tcp;
    const QString text = (udp ? m_address : m_tcpAddress)->text().trimmed();
    const std::optional<HostPort> address = parseHostPort(text);
    if (!address) {
      if (error)
        *error =
            udp ? tr("'%1' is not a UDP address: write host:port, e.g. 127.0.0.1:14550").arg(text)
                : tr("'%1' is not a TCP address: write host:port, e.g. 127.0.0.1:5760").arg(text);
      return false;
    }
    c.host = address->host;
    c.port = address->port;
  }
  *config = c;
  return true;
}

void RobotPanel::setLinkConfig(const LinkConfig& config) {
  if (config.kind == LinkConfig::Kind::Udp || config.kind == LinkConfig::Kind::Tcp) {
    const bool udp = config.kind == LinkConfig::Kind::Udp;
    (udp ? m_udp : m_tcp)->setChecked(true);
    (udp ? m_address : m_tcpAddress)
        ->setText(QStringLiteral("%1:%2").arg(config.host).arg(config.port));
  } else {
    m_serial->setChecked(true);
    m_port->setEditText(config.device);
    const int baud = m_baud->findData(config.baud);
    if (baud >= 0) {
      m_baud->setCurrentIndex(baud);
    } else {
      m_baud->addItem(QString::number(config.baud), config.baud);
      m_baud->setCurrentIndex(m_baud->count() - 1);
    }
  }
}

void RobotPanel::setRobotDescription(const QString& description) {
  m_robot->setText(tr("Robot: %1").arg(description));
}

QString RobotPanel::robotText() const {
  return m_robot->text();
}

void RobotPanel::refreshPorts() {
  const QString current = m_port->currentText();
  m_port->clear();
  for (const SerialPortEntry& entry : listAvailablePorts()) {
    const QString text = entry.description.isEmpty()
                             ? entry.path
                             : QStringLiteral("%1 (%2)").arg(entry.path, entry.description);
    m_port->addItem(text, entry.path);
  }
  if (!current.isEmpty())
    m_port->setEditText(current);
}

// ---- state ---------------------------------------------------------------------------------

LinkState RobotPanel::state() const {
  return m_link->state();
}

bool RobotPanel::isConnected() const {
  return state() != LinkState::Disconnected;
}

bool RobotPanel::uploadBusy() const {
  return m_link->uploadBusy();
}

QString RobotPanel::stateText() const {
  return m_state->text();
}

QString RobotPanel::errorText() const {
  return m_error->isHidden() ? QString() : m_error->text();
}

QString RobotPanel::logText() const {
  return m_log->toPlainText();
}

void RobotPanel::note(const QString& line) {
  // Follow the newest line unless the user scrolled back to read.
  QScrollBar* bar = m_log->verticalScrollBar();
  const bool following = bar->value() >= bar->maximum() - 1;
  m_log->appendPlainText(QTime::currentTime().toString(QStringLiteral("HH:mm:ss.zzz ")) + line);
  if (following)
    bar->setValue(bar->maximum());
}

void RobotPanel::showProblem(const QString& text) {
  m_error->setText(text);
  m_error->show();
  note(text);
  emit problem(text);
}

QString RobotPanel::currentText() const {
  return m_current->text();
}

QString RobotPanel::uploadText() const {
  return m_uploadText->text();
}

void RobotPanel::showUpload() {
  const auto [acknowledged, total] = m_upload;
  const int shown = std::clamp(acknowledged, 0, std::max(1, total));
  m_progress->setRange(0, std::max(1, total));
  m_progress->setValue(shown);
  m_uploadText->setText(total > 0 ? tr("%v / %m acknowledged")
                                        .replace(QStringLiteral("%v"), QLocale().toString(shown))
                                        .replace(QStringLiteral("%m"), QLocale().toString(total))
                                  : tr("No path sent"));
}

void RobotPanel::showCurrent() {
  m_current->setText(m_currentItem.second > 0 ? tr("Current waypoint: %L1 of %L2")
                                                    .arg(m_currentItem.first + 1)
                                                    .arg(m_currentItem.second)
                                              : tr("No mission running"));
}

void RobotPanel::showState() {
  QString text;
  switch (m_shownState) {
    case LinkState::Disconnected:
      text = tr("Disconnected");
      break;
    case LinkState::Connecting:
      text = tr("Connecting...");
      break;
    case LinkState::WaitingForVehicle:
      text = tr("Waiting for the robot's heartbeat");
      break;
    case LinkState::Online:
      text = tr("Online");
      break;
    case LinkState::Lost:
      text = tr("Link lost");
      break;
  }
  m_state->setText(m_stateDetail.isEmpty() ? text
                                           : QStringLiteral("%1 (%2)").arg(text, m_stateDetail));
}

void RobotPanel::onStateChanged(LinkState state, const QString& detail) {
  const LinkState before = std::exchange(m_shownState, state);
  m_stateDetail = detail;
  showState();
  if (state == LinkState::Online)
    m_error->hide();
  if (state == LinkState::Lost)
    showProblem(tr("Link lost: %1").arg(detail.isEmpty() ? tr("the device is gone") : detail));
  else if (before == LinkState::Online && state == LinkState::WaitingForVehicle)
    showProblem(tr("Link lost: no heartbeat from the robot"));
  else if (state == LinkState::Disconnected && !detail.isEmpty() && before == LinkState::Connecting)
    showProblem(tr("Cannot connect: %1").arg(detail));
  if (state == LinkState::Disconnected && before != LinkState::Connecting)
    clearStale();
  // The vehicle's session ended (a lost heartbeat, a restart): what it acknowledged is history.
  if (before == LinkState::Online && state != LinkState::Online && !uploadBusy()) {
    m_upload = {0, 0};
    showUpload();
  }
  showMission();
  updateEnabled();
  emit linkStateChanged(state);
}

void RobotPanel::onStatsChanged(const LinkStats& stats) {
  // The worker's last counters can arrive after the disconnect: they belong to the old link.
  if (m_shownState == LinkState::Disconnected)
    return;
  m_heartbeat->setText(stats.heartbeatAge < 0 ? tr("none yet")
                                              : tr("%L1 s ago").arg(stats.heartbeatAge, 0, 'f', 1));
  m_framesLost->setText(QLocale().toString(stats.framesLost));
  m_bytes->setText(QStringLiteral("%L1 / %L2").arg(stats.bytesIn).arg(stats.bytesOut));
  m_badCrc->setText(QLocale().toString(stats.badCrc));
  // "0"; with a key "12 (unsigned 10, bad signature 2, replayed 0)"; without one, the signed
  // frames dropped (the two never mix in one session).
  const quint64 rejected = stats.rejectedFrames();
  if (rejected == 0)
    m_rejected->setText(QLocale().toString(rejected));
  else if (stats.signedDropped > 0)
    m_rejected->setText(tr("%L1 signed (no signing key set)").arg(stats.signedDropped));
  else
    m_rejected->setText(tr("%L1 (unsigned %L2, bad signature %L3, replayed %L4)")
                            .arg(rejected)
                            .arg(stats.unsignedDropped)
                            .arg(stats.badSignature)
                            .arg(stats.replayed + stats.staleTimestamp));
}

void RobotPanel::clearStale() {
  for (QLabel* value : {m_heartbeat, m_framesLost, m_bytes, m_badCrc, m_rejected})
    value->setText(QStringLiteral("-"));
  m_error->hide();
  forgetMission();
  showVehicle({});
  showMission();
}

void RobotPanel::forgetMission() {
  m_currentItem = {0, 0};
  showCurrent();
  if (!uploadBusy()) {
    m_upload = {0, 0};
    showUpload();
  }
}

void RobotPanel::updateEnabled() {
  const bool connected = isConnected();
  const bool online = isOnline();
  const bool busy = uploadBusy();
  const bool serial = m_serial->isChecked();
  for (QWidget* w : std::initializer_list<QWidget*>{m_serial, m_udp, m_tcp})
    w->setEnabled(!connected);
  m_port->setEnabled(!connected && serial);
  m_refresh->setEnabled(!connected && serial);
  m_baud->setEnabled(!connected && serial);
  m_address->setEnabled(!connected && m_udp->isChecked());
  m_tcpAddress->setEnabled(!connected && m_tcp->isChecked());
  m_signingKey->setEnabled(!connected);
  m_chooseKey->setEnabled(!connected);
  m_connect->setEnabled(!connected);
  m_disconnect->setEnabled(connected);
  using S = mav::MissionState;
  const S mission = missionState();
  const bool driving = mission == S::Running || mission == S::Paused;
  m_send->setEnabled(online && !busy && !driving);
  m_cancel->setEnabled(busy);
  m_start->setEnabled(online && !busy &&
                      (mission == S::Ready || mission == S::Holding || mission == S::EStopped ||
                       mission == S::Done));
  m_pause->setEnabled(online && mission == S::Running);
  m_continue->setEnabled(online && mission == S::Paused);
  m_stop->setEnabled(online && driving);
  m_emergencyAction->setEnabled(connected);
}

// ---- connection ----------------------------------------------------------------------------

void RobotPanel::connectLink() {
  LinkConfig config;
  QString error;
  if (!linkConfig(&config, &error)) {
    showProblem(error);
    return;
  }
  connectTo(config);
}

void RobotPanel::connectTo(const LinkConfig& config) {
  setLinkConfig(config);
  m_error->hide();
  // The key is read now, from a file only its owner may read; the panel keeps only the path.
  std::optional<mav::SigningKey> key;
  const QString keyFile = m_signingKey->text().trimmed();
  try {
    key = readSigningOption(keyFile, {});
  } catch (const std::exception& e) {
    showProblem(tr("Not connected: %1").arg(QString::fromUtf8(e.what())));
    return;
  }
  m_link->setSigning(key, key ? signingClockFile(QStringLiteral("bulldozer-studio")) : QString());
  note(tr("Connecting to %1").arg(describe(config)) +
       (key ? QStringLiteral(" (signed)") : QString()));
  m_link->connectLink(config);
}

void RobotPanel::setSigningKeyFile(const QString& path) {
  m_signingKey->setText(path);
}

void RobotPanel::disconnectLink() {
  m_link->disconnectLink();
}

}  // namespace bd
