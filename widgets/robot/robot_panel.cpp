// SPDX-License-Identifier: MIT
// RobotPanel: made, laid out (the link box, the status box, the mission box, the log) and
// retranslated. What it shows of the link: robot_panel_link.cpp; the mission: robot_panel_mission.cpp.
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
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QRadioButton>
#include <QScrollArea>
#include <QSplitter>
#include <QStyle>
#include <QTextDocument>
#include <QTextOption>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>


namespace bd {

namespace {

constexpr int kLogLines = 1000;  // the log view keeps the newest lines only
constexpr int kLogMinimumHeight = 130;  // px: nine lines, whatever else the panel shows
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
  // What the user acts on first (the link, then the mission's buttons), the counters below.
  column->addWidget(makeLinkBox());
  column->addWidget(makeMissionBox());
  column->addWidget(makeStatusBox());
  m_log = new QPlainTextEdit;
  m_log->setObjectName(QStringLiteral("robotLog"));
  m_log->setReadOnly(true);
  // A long frame wraps (anywhere, for a run without spaces): no line is cut at the edge.
  m_log->setLineWrapMode(QPlainTextEdit::WidgetWidth);
  m_log->setWordWrapMode(QTextOption::WrapAtWordBoundaryOrAnywhere);
  m_log->setMaximumBlockCount(kLogLines);
  m_log->setMinimumHeight(kLogMinimumHeight);
  m_log->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::MinimumExpanding);
  m_log->setFont(QFont(QStringLiteral("monospace"), 9));
  // The link's lines are English: left to right and left-aligned in every language; a line that
  // starts in Arabic (a note translated) takes its own direction from its first letter.
  m_log->setLayoutDirection(Qt::LeftToRight);
  QTextOption option = m_log->document()->defaultTextOption();
  option.setTextDirection(Qt::LayoutDirectionAuto);
  m_log->document()->setDefaultTextOption(option);
  auto* logBox = new QGroupBox;
  m_texts.bind([logBox] { logBox->setTitle(tr("Log")); });
  auto* logLayout = new QVBoxLayout(logBox);
  logLayout->addWidget(m_log);
  column->addStretch(1);
  auto* scroll = new QScrollArea;
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  // The content follows the dock's width (its widest row is a few pixels over a narrow dock: a
  // horizontal scroll bar took the height of a row to show them).
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setWidget(content);
  // The log below the controls, never scrolled out of view with them; the user moves the split.
  auto* split = new QSplitter(Qt::Vertical);
  split->setObjectName(QStringLiteral("robotSplit"));
  split->setChildrenCollapsible(false);
  split->addWidget(scroll);
  split->addWidget(logBox);
  // The controls first: the log opens at about its minimum (nine lines); the split moves.
  split->setStretchFactor(0, 1);
  split->setStretchFactor(1, 0);
  split->setSizes({1000, 220});

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(m_emergency);
  layout->addWidget(split, 1);

  wireLink();
  refreshPorts();
  updateEnabled();
  showState();  // "Disconnected", in the language of the moment
  showMission();
  showVehicle({});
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
  // The count under the bar, not on it: a bar's own text is unreadable right to left (Fusion
  // draws it in the highlight's colour over the empty groove).
  m_progress = new QProgressBar;
  m_progress->setObjectName(QStringLiteral("uploadProgress"));
  m_progress->setTextVisible(false);
  m_uploadText = new QLabel;
  m_uploadText->setObjectName(QStringLiteral("uploadText"));
  m_uploadText->setWordWrap(true);
  layout->addWidget(m_progress);
  layout->addWidget(m_uploadText);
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
    showUpload();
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

void RobotPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    m_texts.retranslate();
    showState();
    showMission();
    showVehicle(isConnected() ? m_link->vehicle() : VehicleInfo{});
  }
  QWidget::changeEvent(event);
}

}  // namespace bd
