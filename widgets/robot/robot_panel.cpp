// SPDX-License-Identifier: MIT
#include "widgets/robot/robot_panel.h"

#include <QAction>
#include <QComboBox>
#include <QEvent>
#include <QFormLayout>
#include <QFileDialog>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QRadioButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QStyle>
#include <QTime>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <utility>

#include "transport/link_signing.h"
#include "transport/serial_transport.h"

namespace bd {

namespace {

constexpr int kLogLines = 1000;  // the log view keeps the newest lines only
const int kBaudRates[] = {9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600};

QPushButton* button(const QString& name) {
  auto* b = new QPushButton;
  b->setObjectName(name);
  return b;
}

QLabel* valueLabel(const QString& name) {
  auto* l = new QLabel(QStringLiteral("-"));
  l->setObjectName(name);
  l->setTextInteractionFlags(Qt::TextSelectableByMouse);
  l->setWordWrap(true);
  return l;
}

}  // namespace

RobotPanel::RobotPanel(LinkApi* link, QWidget* parent) : QWidget(parent), m_link(link) {
  setObjectName(QStringLiteral("robotPanel"));
  m_emergencyAction = new QAction(this);
  m_emergencyAction->setObjectName(QStringLiteral("emergencyStop"));
  // Ctrl+Space, and the Pause key where a keyboard has one; from anywhere in the application.
  m_emergencyAction->setShortcuts(
      {QKeySequence(Qt::CTRL | Qt::Key_Space), QKeySequence(Qt::Key_Pause)});
  m_emergencyAction->setShortcutContext(Qt::ApplicationShortcut);
  m_texts.bind([this] {
    m_emergencyAction->setText(tr("Emergency Stop"));
    m_emergencyAction->setToolTip(
        tr("Stop the robot's wheels at once (Ctrl+Space or Pause): MAV_CMD_COMPONENT_ARM_DISARM, "
           "forced"));
  });
  connect(m_emergencyAction, &QAction::triggered, this, &RobotPanel::emergencyStop);
  addAction(m_emergencyAction);

  // The emergency stop stays on top, outside the scrolling part, so it is always in view.
  m_emergency = new QToolButton;
  m_emergency->setObjectName(QStringLiteral("emergencyButton"));
  m_emergency->setDefaultAction(m_emergencyAction);
  m_emergency->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  m_emergency->setMinimumHeight(40);
  m_emergency->setStyleSheet(QStringLiteral(
      "QToolButton { background: #c62828; color: white; font-weight: bold; font-size: 14px;"
      " border-radius: 4px; } QToolButton:disabled { background: #d9a3a3; color: #f4e6e6; }"));

  auto* content = new QWidget;
  auto* column = new QVBoxLayout(content);
  column->addWidget(makeLinkBox());
  column->addWidget(makeStatusBox());
  column->addWidget(makeMissionBox());
  m_log = new QPlainTextEdit;
  m_log->setObjectName(QStringLiteral("robotLog"));
  m_log->setReadOnly(true);
  m_log->setLineWrapMode(QPlainTextEdit::NoWrap);  // one line per message
  m_log->setMaximumBlockCount(kLogLines);
  m_log->setMinimumHeight(120);
  m_log->setFont(QFont(QStringLiteral("monospace"), 8));
  auto* logBox = new QGroupBox;
  m_texts.bind([logBox] { logBox->setTitle(tr("Log")); });
  auto* logLayout = new QVBoxLayout(logBox);
  logLayout->addWidget(m_log);
  column->addWidget(logBox, 1);
  auto* scroll = new QScrollArea;
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setWidget(content);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(m_emergency);
  layout->addWidget(scroll, 1);

  wireLink();
  refreshPorts();
  updateEnabled();
  showState();  // "Disconnected", in the language of the moment
}

RobotPanel::~RobotPanel() = default;

QWidget* RobotPanel::makeLinkBox() {
  auto* box = new QGroupBox;
  auto* grid = new QGridLayout(box);
  m_serial = new QRadioButton;
  m_serial->setObjectName(QStringLiteral("serialChoice"));
  m_udp = new QRadioButton;
  m_udp->setObjectName(QStringLiteral("udpChoice"));
  m_udp->setChecked(true);
  m_tcp = new QRadioButton;
  m_tcp->setObjectName(QStringLiteral("tcpChoice"));
  m_port = new QComboBox;
  m_port->setObjectName(QStringLiteral("portList"));
  m_port->setEditable(true);  // a device the list does not show, e.g. a pseudo-terminal
  m_port->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  m_port->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  m_port->setMinimumContentsLength(8);  // long descriptions must not widen the dock
  m_refresh = new QToolButton;
  m_refresh->setObjectName(QStringLiteral("refreshPorts"));
  m_refresh->setIcon(style()->standardIcon(QStyle::SP_BrowserReload));
  m_refresh->setToolButtonStyle(Qt::ToolButtonIconOnly);  // the dock is narrow
  m_baud = new QComboBox;
  m_baud->setObjectName(QStringLiteral("baudRate"));
  for (int rate : kBaudRates)
    m_baud->addItem(QString::number(rate), rate);
  m_baud->setCurrentIndex(m_baud->findData(115200));
  m_address = new QLineEdit(QStringLiteral("127.0.0.1:14550"));
  m_address->setObjectName(QStringLiteral("udpAddress"));
  m_tcpAddress = new QLineEdit(QStringLiteral("127.0.0.1:5760"));
  m_tcpAddress->setObjectName(QStringLiteral("tcpAddress"));
  m_signingKey = new QLineEdit;
  m_signingKey->setObjectName(QStringLiteral("signingKeyFile"));
  m_chooseKey = new QToolButton;
  m_chooseKey->setObjectName(QStringLiteral("chooseSigningKey"));
  m_chooseKey->setText(QStringLiteral("..."));
  auto* keyLabel = new QLabel;
  m_robot = valueLabel(QStringLiteral("robotDescription"));
  m_changeRobot = button(QStringLiteral("changeRobot"));
  m_connect = button(QStringLiteral("connectLink"));
  m_disconnect = button(QStringLiteral("disconnectLink"));
  auto* baud = new QLabel;
  m_texts.bind([this, box, baud, keyLabel] {
    keyLabel->setText(tr("Signing key"));
    m_signingKey->setPlaceholderText(tr("none (unsigned)"));
    m_signingKey->setToolTip(
        tr("A MAVLink 2 signing key file (bulldozer key new FILE): the link is signed with it and "
           "only frames signed with it are accepted"));
    m_chooseKey->setToolTip(tr("Choose the signing key file"));
    box->setTitle(tr("Link"));
    m_serial->setText(tr("Serial"));
    m_udp->setText(tr("UDP"));
    m_tcp->setText(tr("TCP"));
    m_refresh->setText(tr("Refresh"));
    m_refresh->setToolTip(tr("Look for serial ports again"));
    m_address->setToolTip(tr("host:port this workstation listens on; the robot sends to it"));
    m_tcpAddress->setToolTip(
        tr("host:port the robot or simulator listens on; this workstation connects to it "
           "(ArduPilot SITL: 127.0.0.1:5760)"));
    m_robot->setToolTip(
        tr("The document's robot (Parameters > Robot): the path is planned for its footprint and "
           "checked against it before it is sent"));
    m_changeRobot->setText(tr("Change..."));
    m_changeRobot->setToolTip(tr("Choose the robot in the Parameters panel"));
    m_connect->setText(tr("Connect"));
    m_disconnect->setText(tr("Disconnect"));
    baud->setText(tr("Baud"));
  });

  grid->addWidget(m_serial, 0, 0);
  grid->addWidget(m_port, 0, 1);
  grid->addWidget(m_refresh, 0, 2);
  grid->addWidget(baud, 1, 0);
  grid->addWidget(m_baud, 1, 1, 1, 2);
  grid->addWidget(m_udp, 2, 0);
  grid->addWidget(m_address, 2, 1, 1, 2);
  grid->addWidget(m_tcp, 3, 0);
  grid->addWidget(m_tcpAddress, 3, 1, 1, 2);
  grid->addWidget(keyLabel, 4, 0);
  grid->addWidget(m_signingKey, 4, 1);
  grid->addWidget(m_chooseKey, 4, 2);
  auto* robot = new QHBoxLayout;
  robot->addWidget(m_robot, 1);
  robot->addWidget(m_changeRobot, 0, Qt::AlignTop);
  grid->addLayout(robot, 5, 0, 1, 3);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(m_connect);
  buttons->addWidget(m_disconnect);
  grid->addLayout(buttons, 6, 0, 1, 3);
  connect(m_chooseKey, &QToolButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Choose the signing key file"),
                                                      m_signingKey->text());
    if (!path.isEmpty())
      setSigningKeyFile(path);
  });

  connect(m_refresh, &QToolButton::clicked, this, &RobotPanel::refreshPorts);
  connect(m_connect, &QPushButton::clicked, this, &RobotPanel::connectLink);
  connect(m_disconnect, &QPushButton::clicked, this, &RobotPanel::disconnectLink);
  for (QRadioButton* choice : {m_serial, m_udp, m_tcp})
    connect(choice, &QRadioButton::toggled, this, &RobotPanel::updateEnabled);
  connect(m_changeRobot, &QPushButton::clicked, this, &RobotPanel::changeRobotRequested);
  return box;
}

QWidget* RobotPanel::makeStatusBox() {
  auto* box = new QGroupBox;
  auto* form = new QFormLayout(box);
  m_state = valueLabel(QStringLiteral("linkState"));
  m_heartbeat = valueLabel(QStringLiteral("heartbeatAge"));
  m_framesLost = valueLabel(QStringLiteral("framesLost"));
  m_bytes = valueLabel(QStringLiteral("bytesInOut"));
  m_badCrc = valueLabel(QStringLiteral("badCrc"));
  m_rejected = valueLabel(QStringLiteral("rejectedFrames"));
  m_mission = valueLabel(QStringLiteral("missionState"));
  m_vehicle = valueLabel(QStringLiteral("vehicleStatus"));
  m_mission->setStyleSheet(QStringLiteral("font-weight: bold;"));
  QLabel* labels[8];
  for (QLabel*& label : labels)
    label = new QLabel;
  form->addRow(labels[5], m_mission);
  form->addRow(labels[6], m_vehicle);
  form->addRow(labels[0], m_state);
  form->addRow(labels[1], m_heartbeat);
  form->addRow(labels[2], m_framesLost);
  form->addRow(labels[3], m_bytes);
  form->addRow(labels[4], m_badCrc);
  form->addRow(labels[7], m_rejected);
  m_texts.bind([box, labels] {
    box->setTitle(tr("Status"));
    labels[0]->setText(tr("State"));
    labels[1]->setText(tr("Heartbeat"));
    labels[2]->setText(tr("Frames lost"));
    labels[3]->setText(tr("Bytes in / out"));
    labels[4]->setText(tr("Bad CRC"));
    labels[5]->setText(tr("Mission"));
    labels[6]->setText(tr("Vehicle"));
    labels[7]->setText(tr("Rejected frames"));
    labels[7]->setToolTip(
        tr("Frames dropped by MAVLink 2 signing: unsigned, signed with another key, or replayed"));
  });
  m_error = new QLabel;
  m_error->setObjectName(QStringLiteral("linkError"));
  m_error->setWordWrap(true);
  m_error->setStyleSheet(QStringLiteral("color: #b71c1c; font-weight: bold;"));
  m_error->hide();
  form->addRow(m_error);
  return box;
}

QWidget* RobotPanel::makeMissionBox() {
  auto* box = new QGroupBox;
  auto* layout = new QVBoxLayout(box);
  auto* upload = new QHBoxLayout;
  m_send = button(QStringLiteral("sendPath"));
  m_cancel = button(QStringLiteral("cancelUpload"));
  upload->addWidget(m_send, 1);
  upload->addWidget(m_cancel);
  layout->addLayout(upload);
  m_progress = new QProgressBar;
  m_progress->setObjectName(QStringLiteral("uploadProgress"));
  m_progress->setRange(0, 1);
  m_progress->setValue(0);
  layout->addWidget(m_progress);
  auto* drive = new QGridLayout;
  drive->setSpacing(4);
  m_start = button(QStringLiteral("startMission"));
  m_pause = button(QStringLiteral("pauseMission"));
  m_continue = button(QStringLiteral("continueMission"));
  m_stop = button(QStringLiteral("stopMission"));
  drive->addWidget(m_start, 0, 0);
  drive->addWidget(m_stop, 0, 1);
  drive->addWidget(m_pause, 1, 0);
  drive->addWidget(m_continue, 1, 1);
  layout->addLayout(drive);
  m_current = new QLabel;
  m_current->setObjectName(QStringLiteral("missionCurrent"));
  m_texts.bind([this, box] {
    box->setTitle(tr("Mission"));
    m_send->setText(tr("Send Path"));
    m_send->setToolTip(tr("Upload the planned path to the robot (MAVLink mission upload)"));
    m_cancel->setText(tr("Cancel"));
    m_cancel->setToolTip(tr("Cancel the upload: the robot keeps its previous path"));
    m_progress->setFormat(tr("%v / %m acknowledged"));
    m_start->setText(tr("Start"));
    m_pause->setText(tr("Pause"));
    m_continue->setText(tr("Continue"));
    m_stop->setText(tr("Stop"));
    m_stop->setToolTip(tr("Brake, hold, and end the mission"));
    showCurrent();
  });
  layout->addWidget(m_current);

  connect(m_send, &QPushButton::clicked, this, &RobotPanel::sendRequested);
  connect(m_cancel, &QPushButton::clicked, this, &RobotPanel::cancelUpload);
  connect(m_start, &QPushButton::clicked, this, &RobotPanel::startMission);
  connect(m_pause, &QPushButton::clicked, this, &RobotPanel::pauseMission);
  connect(m_continue, &QPushButton::clicked, this, &RobotPanel::continueMission);
  connect(m_stop, &QPushButton::clicked, this, &RobotPanel::stopMission);
  return box;
}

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
  showMission();
  updateEnabled();
  emit linkStateChanged(state);
}

void RobotPanel::onStatsChanged(const LinkStats& stats) {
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
  m_progress->setRange(0, std::max(1, total));
  m_progress->setValue(0);
  note(tr("Sending a path of %1 waypoints").arg(total));
  return true;
}

void RobotPanel::onUploadProgress(int acknowledged, int total) {
  m_progress->setRange(0, std::max(1, total));
  m_progress->setValue(acknowledged);
}

void RobotPanel::onUploadFinished(bool ok, const QString& message) {
  if (ok) {
    m_progress->setValue(m_progress->maximum());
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

void RobotPanel::clearStale() {
  m_heartbeat->setText(QStringLiteral("-"));
  m_framesLost->setText(QStringLiteral("-"));
  m_bytes->setText(QStringLiteral("-"));
  m_badCrc->setText(QStringLiteral("-"));
  m_error->hide();
  m_currentItem = {0, 0};
  m_progress->setRange(0, 1);
  m_progress->setValue(0);
  showCurrent();
  showVehicle({});
  showMission();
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

void RobotPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    m_texts.retranslate();
    showState();
  }
  QWidget::changeEvent(event);
}

}  // namespace bd
