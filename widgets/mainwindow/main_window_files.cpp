// SPDX-License-Identifier: MIT
// MainWindow: opening, saving, exporting, recent files, drag and drop (autosave and recovery:
// main_window_recovery.cpp).
#include <QCheckBox>
#include <QCoreApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QMenu>
#include <QMimeData>
#include <QSpinBox>
#include <QStatusBar>
#include <memory>
#include <optional>

#include "planner/core/input_error.h"
#include "planner/map/map_limits.h"
#include "planner/registry/planner_registry.h"
#include "planner/tracking/robot_profile.h"
#include "widgets/canvas/map_canvas.h"
#include "widgets/common/prompter.h"
#include "widgets/document/document_files.h"
#include "widgets/document/map_document.h"
#include "widgets/export/canvas_export.h"
#include "widgets/export/path_export.h"
#include "widgets/fieldview/animation_dialog.h"
#include "widgets/fieldview/fill_explorer.h"
#include "widgets/fieldview/fill_explorer_dock.h"
#include "widgets/fieldview/view_export.h"
#include "widgets/mainwindow/default_paths.h"
#include "widgets/mainwindow/file_opener.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/planning/plan_controller.h"
#include "widgets/planning/plan_session.h"

namespace bd {

namespace {

constexpr int kMaxRecent = 10;

QString mapFilter() {
  return QCoreApplication::translate(
      "MainWindow",
      "Maps and scenarios (*.yaml *.yml *.png *.pgm *.ppm *.bmp *.jpg *.jpeg "
      "*.tif *.tiff *.map);;All files (*)");
}

// The parameters with the robot a map is made for (`robot:` in its YAML): the point robot or a
// profile's radius and clearance, where the planner takes them; a scenario's own robot-radius and
// clearance stay. nullopt for a name that is no robot.
std::optional<ParameterSet> withMapRobot(const std::string& robotName, const ParameterSpecs& specs,
                                         ParameterSet parameters, bool scenario) {
  RobotProfile robot;  // the point robot: radius and clearance 0
  if (robotName != "point") {
    const auto profile = findRobotProfile(robotName);
    if (!profile)
      return std::nullopt;
    robot = *profile;
  }
  const ParameterSet own = parameters;
  applyRobot(robot, specs, parameters);
  if (scenario)
    for (const char* name : {"robot-radius", "clearance"})
      if (auto value = own.raw(name))
        parameters.set(name, *value);
  return parameters;
}

bool isMapFile(const QString& path) {
  static const QStringList suffixes{"yaml", "yml",  "png", "pgm",  "ppm", "bmp",
                                    "jpg",  "jpeg", "tif", "tiff", "map"};
  return suffixes.contains(QFileInfo(path).suffix().toLower());
}

}  // namespace

bool MainWindow::openFile(const QString& path) {
  try {
    return showOpened(path, readDocumentFile(path, m_document->plannerName()));
  } catch (const std::exception& e) {
    reportOpenError(path, QString::fromUtf8(e.what()));
    return false;
  }
}

bool MainWindow::isOpening() const {
  return m_opener && m_opener->isBusy();
}

bool MainWindow::openFileInBackground(const QString& path) {
  if (!m_opener) {
    m_opener = new FileOpener(this);
    connect(m_opener, &FileOpener::opened, this,
            [this](const QString& file, std::shared_ptr<DocumentContents> contents) {
              m_openingIndicator->hide();
              statusBar()->clearMessage();
              // Edited while the file was read: ask again before replacing those edits.
              const bool go = m_document->undoStack()->index() == m_undoIndexAtOpen || maybeSave();
              emit fileOpened(file, go && showOpened(file, std::move(*contents)));
            });
    connect(m_opener, &FileOpener::failed, this, [this](const QString& file, const QString& why) {
      m_openingIndicator->hide();
      statusBar()->clearMessage();
      reportOpenError(file, why);
      emit fileOpened(file, false);
    });
  }
  if (!m_opener->open(path, m_document->plannerName())) {
    statusBar()->showMessage(tr("Still opening %1; try again when it is shown.")
                                 .arg(QDir::toNativeSeparators(m_opener->pendingPath())),
                             4000);
    return false;
  }
  m_undoIndexAtOpen = m_document->undoStack()->index();
  statusBar()->showMessage(tr("Opening %1...").arg(QDir::toNativeSeparators(path)));
  m_openingIndicator->show();
  return true;
}

void MainWindow::reportOpenError(const QString& path, const QString& message) {
  error(tr("Cannot Open Map"),
        tr("Cannot open %1:\n%2").arg(QDir::toNativeSeparators(path), message));
}

bool MainWindow::showOpened(const QString& path, DocumentContents c) {
  // A plain map keeps the planner settings in use; a scenario brings its own. A map made for a
  // robot (issue #26: map3's gaps pass only a point robot) opens with it, so it plans at once.
  const std::string planner = c.scenario ? c.plannerName : m_document->plannerName();
  ParameterSet parameters = c.scenario ? c.parameters : m_document->parameters();
  QString unknownRobot;
  if (!c.robot.empty()) {
    const std::unique_ptr<Planner> made =
        m_options.plannerFactory ? m_options.plannerFactory(planner) : makePlanner(planner);
    const ParameterSpecs specs = made ? made->parameters() : ParameterSpecs{};
    if (auto withRobot = withMapRobot(c.robot, specs, parameters, c.scenario))
      parameters = std::move(*withRobot);
    else
      unknownRobot = QString::fromStdString(c.robot);
  }
  m_document->load(std::move(c.map), c.start, c.goal, planner, parameters,
                   QFileInfo(path).absoluteFilePath());
  m_isScenario = c.scenario;
  m_autosavedIndex = -1;
  if (!isShippedMap(path))  // an example's folder is no place to save the user's work
    m_lastDirectory = QFileInfo(path).absolutePath();
  addRecentFile(QFileInfo(path).absoluteFilePath());
  if (unknownRobot.isEmpty())
    statusBar()->showMessage(tr("Opened %1").arg(QDir::toNativeSeparators(path)), 4000);
  else
    statusBar()->showMessage(tr("Opened %1; its robot \"%2\" is not a known robot: the robot in "
                                "use is kept.")
                                 .arg(QDir::toNativeSeparators(path), unknownRobot),
                             8000);
  // A valid map with an unplannable start or goal opens (the Start and Goal tools fix it), with a
  // warning saying what to fix.
  const QString problem =
      endpointProblem(m_document->map(), m_document->start(), m_document->goal());
  if (!problem.isEmpty()) {
    error(tr("Cannot Plan on This Map Yet"),
          tr("%1: %2\nMove the start (S) or the goal (G) to a free place to plan.")
              .arg(QDir::toNativeSeparators(path), problem));
  }
  return true;
}

bool MainWindow::openDefaultMap() {
  const QString path = findDataFile(QStringLiteral("maps/map4.yaml"));
  if (path.isEmpty()) {
    statusBar()->showMessage(
        tr("The default map maps/map4.yaml was not found; showing an empty map."), 8000);
    return false;
  }
  return openFile(path);
}

bool MainWindow::saveTo(const QString& path) {
  try {
    saveDocumentFile(*m_document, path);
  } catch (const std::exception& e) {
    error(tr("Cannot Save"), tr("Cannot save %1:\n%2\nThe previous file, if any, is unchanged.")
                                 .arg(QDir::toNativeSeparators(path), QString::fromUtf8(e.what())));
    return false;
  }
  m_document->setFilePath(QFileInfo(path).absoluteFilePath());
  m_document->markSaved();
  m_isScenario = true;
  m_lastDirectory = QFileInfo(path).absolutePath();
  addRecentFile(QFileInfo(path).absoluteFilePath());
  statusBar()->showMessage(tr("Saved %1").arg(QDir::toNativeSeparators(path)), 4000);
  return true;
}

bool MainWindow::save() {
  if (m_isScenario && !m_document->filePath().isEmpty())
    return saveTo(m_document->filePath());
  return saveAsWithDialog();
}

QString MainWindow::dialogFolder() const {
  if (!m_lastDirectory.isEmpty() && QFileInfo(m_lastDirectory).isDir() &&
      !isShippedMap(m_lastDirectory))
    return m_lastDirectory;
  return documentsFolder();
}

QString MainWindow::saveSuggestion() const {
  const QString path = m_document->filePath();
  if (path.isEmpty())
    return dialogFolder();
  // Beside the file it was opened from, unless that is a shipped example: then where the user
  // saved last, or their documents folder.
  const QFileInfo info(path);
  const QString folder = isShippedMap(path) ? dialogFolder() : info.absolutePath();
  return folder + '/' + info.completeBaseName() + (m_isScenario ? "" : "_scenario") + ".yaml";
}

bool MainWindow::saveAsWithDialog() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save Scenario"), saveSuggestion(),
                                                    tr("Scenario (*.yaml)"));
  return !path.isEmpty() && saveTo(path);
}

void MainWindow::openWithDialog() {
  if (!maybeSave())
    return;
  const QString path =
      QFileDialog::getOpenFileName(this, tr("Open Map"), dialogFolder(), mapFilter());
  if (!path.isEmpty())
    openFileInBackground(path);
}

bool MainWindow::maybeSave() {
  if (!m_document->isModified())
    return true;
  const QString name = m_document->filePath().isEmpty()
                           ? tr("the new map")
                           : QFileInfo(m_document->filePath()).fileName();
  switch (m_prompter->askSaveChanges(this, name)) {
    case Prompter::SaveChoice::Save:
      return save();
    case Prompter::SaveChoice::Discard:
      return true;
    case Prompter::SaveChoice::Cancel:
      return false;
  }
  return false;
}

bool MainWindow::exportPath(const QString& file) {
  const auto& plan = m_session->current();
  if (!plan || plan->result.path.empty()) {
    error(tr("Cannot Export Path"),
          tr("There is no planned path to export to %1.").arg(QDir::toNativeSeparators(file)));
    return false;
  }
  const QString problem = writePathFile(file, plan->result.path, *plan->problem.map);
  if (!problem.isEmpty()) {
    error(tr("Cannot Export Path"),
          tr("Cannot write %1:\n%2").arg(QDir::toNativeSeparators(file), problem));
    return false;
  }
  statusBar()->showMessage(tr("Exported the path to %1").arg(QDir::toNativeSeparators(file)), 4000);
  return true;
}

bool MainWindow::exportCanvas(const QString& file) {
  const QString problem = exportCanvasImage(*m_canvas, file);
  if (!problem.isEmpty()) {
    error(tr("Cannot Export Image"),
          tr("Cannot write %1:\n%2").arg(QDir::toNativeSeparators(file), problem));
    return false;
  }
  statusBar()->showMessage(tr("Exported the image to %1").arg(QDir::toNativeSeparators(file)),
                           4000);
  return true;
}

void MainWindow::exportPathWithDialog() {
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Export Path"), dialogFolder() + "/path.csv",
      tr("CSV, pixels (*.csv);;nav_msgs/Path JSON (*.json);;nav_msgs/Path YAML (*.yaml);;"
         "QGroundControl plan (*.plan);;Mission Planner waypoints (*.waypoints)"));
  if (!path.isEmpty())
    exportPath(path);
}

void MainWindow::exportFillViewWithDialog() {
  auto* dock = findChild<FillExplorerDock*>();
  if (!dock)
    return;
  dock->show();  // the view exported is the one the user sees
  dock->raise();
  FillExplorer* explorer = dock->explorer();
  exportViewWithDialog(this, explorer->currentViewName(),
                       [explorer](const QString& file) { return explorer->exportCurrentView(file); });
}

void MainWindow::exportFillAnimationWithDialog() {
  auto* dock = findChild<FillExplorerDock*>();
  if (!dock)
    return;
  dock->show();  // the frames are the views the user sees
  dock->raise();
  exportAnimationWithDialog(this, *dock->explorer());
}

void MainWindow::exportCanvasWithDialog() {
  const QString path =
      QFileDialog::getSaveFileName(this, tr("Export Image"), dialogFolder() + "/map.png",
                                   tr("PNG image (*.png);;SVG drawing (*.svg);;PDF (*.pdf)"));
  if (!path.isEmpty())
    exportCanvas(path);
}

void MainWindow::newMapWithDialog() {
  if (!maybeSave())
    return;
  QDialog dialog(this);
  dialog.setWindowTitle(tr("New Map"));
  auto* form = new QFormLayout(&dialog);
  auto* width = new QSpinBox(&dialog);
  auto* height = new QSpinBox(&dialog);
  auto* resolution = new QDoubleSpinBox(&dialog);
  width->setRange(1, static_cast<int>(kMaxMapSide));
  height->setRange(1, static_cast<int>(kMaxMapSide));
  width->setValue(100);
  height->setValue(100);
  resolution->setDecimals(4);
  resolution->setRange(0.0001, 100);
  resolution->setValue(0.05);
  resolution->setSuffix(tr(" m/px"));
  form->addRow(tr("Width (px)"), width);
  form->addRow(tr("Height (px)"), height);
  form->addRow(tr("Resolution"), resolution);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
  form->addRow(buttons);
  connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  if (dialog.exec() != QDialog::Accepted || !mapSizeAllowed(width->value(), height->value()))
    return;
  m_document->newMap(width->value(), height->value(), resolution->value());
  m_document->setFilePath({});
  m_isScenario = false;
}

void MainWindow::resizeMapWithDialog() {
  QDialog dialog(this);
  dialog.setWindowTitle(tr("Resize Map"));
  auto* form = new QFormLayout(&dialog);
  auto* width = new QSpinBox(&dialog);
  auto* height = new QSpinBox(&dialog);
  width->setRange(1, static_cast<int>(kMaxMapSide));
  height->setRange(1, static_cast<int>(kMaxMapSide));
  width->setValue(m_document->map().width());
  height->setValue(m_document->map().height());
  form->addRow(tr("Width (px)"), width);
  form->addRow(tr("Height (px)"), height);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
  form->addRow(buttons);
  connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  if (dialog.exec() == QDialog::Accepted && mapSizeAllowed(width->value(), height->value()))
    m_document->resizeMap(width->value(), height->value());
}

// Where the map lies on the Earth: latitude and longitude of its world origin and the heading of
// its +y axis, saved with the map; ArduPilot and PX4 robots take their waypoints through it.
void MainWindow::editDatumWithDialog() {
  QDialog dialog(this);
  dialog.setWindowTitle(tr("Geodetic Datum"));
  auto* form = new QFormLayout(&dialog);
  auto* none = new QCheckBox(tr("The map has no place on the Earth"), &dialog);
  const auto degrees = [&dialog](double min, double max, int decimals, double value) {
    auto* box = new QDoubleSpinBox(&dialog);
    box->setRange(min, max);
    box->setDecimals(decimals);
    box->setValue(value);
    box->setSuffix(QStringLiteral(" \u00b0"));
    return box;
  };
  const std::optional<GeoDatum> current = m_document->map().datum();
  const GeoDatum shown = current.value_or(GeoDatum{});
  QDoubleSpinBox* latitude = degrees(-89.9, 89.9, 7, shown.latitude);
  QDoubleSpinBox* longitude = degrees(-180.0, 180.0, 7, shown.longitude);
  QDoubleSpinBox* heading = degrees(0.0, 359.999, 3, shown.heading);
  latitude->setObjectName(QStringLiteral("datumLatitude"));
  longitude->setObjectName(QStringLiteral("datumLongitude"));
  heading->setObjectName(QStringLiteral("datumHeading"));
  heading->setToolTip(tr("The compass bearing of the map's up (+y) axis, clockwise from true north"));
  none->setChecked(!current);
  form->addRow(none);
  form->addRow(tr("Latitude of the world origin"), latitude);
  form->addRow(tr("Longitude of the world origin"), longitude);
  form->addRow(tr("Heading of the map's up axis"), heading);
  const auto enable = [=] {
    for (QWidget* w : std::initializer_list<QWidget*>{latitude, longitude, heading})
      w->setEnabled(!none->isChecked());
  };
  connect(none, &QCheckBox::toggled, &dialog, enable);
  enable();
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
  form->addRow(buttons);
  connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  if (dialog.exec() != QDialog::Accepted)
    return;
  if (none->isChecked())
    m_document->setDatum(std::nullopt);
  else
    m_document->setDatum(GeoDatum{latitude->value(), longitude->value(), heading->value()});
}

bool MainWindow::mapSizeAllowed(int width, int height) {
  try {
    checkMapSize(width, height, tr("New size").toStdString());
  } catch (const std::exception& e) {
    error(tr("Map Too Large"), QString::fromUtf8(e.what()));
    return false;
  }
  return true;
}

void MainWindow::addRecentFile(const QString& path) {
  m_recentFiles.removeAll(path);
  m_recentFiles.prepend(path);
  while (m_recentFiles.size() > kMaxRecent)
    m_recentFiles.removeLast();
  updateRecentMenu();
}

void MainWindow::updateRecentMenu() {
  if (!m_recentMenu)
    return;
  m_recentMenu->clear();
  // Queued: both handlers rebuild this menu, which deletes the action being triggered; they run
  // after its triggered() has returned.
  for (const QString& path : m_recentFiles) {
    QAction* action = m_recentMenu->addAction(QDir::toNativeSeparators(path));
    connect(
        action, &QAction::triggered, this,
        [this, path] {
          if (maybeSave())
            openFileInBackground(path);
        },
        Qt::QueuedConnection);
  }
  m_recentMenu->setEnabled(!m_recentFiles.isEmpty());
  if (!m_recentFiles.isEmpty()) {
    m_recentMenu->addSeparator();
    connect(
        m_recentMenu->addAction(tr("Clear Recent Files")), &QAction::triggered, this,
        [this] {
          m_recentFiles.clear();
          updateRecentMenu();
        },
        Qt::QueuedConnection);
  }
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  const auto urls = event->mimeData()->urls();
  if (urls.size() == 1 && urls.front().isLocalFile() && isMapFile(urls.front().toLocalFile()))
    event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const auto urls = event->mimeData()->urls();
  if (urls.isEmpty() || !urls.front().isLocalFile())
    return;
  event->acceptProposedAction();
  if (maybeSave())
    openFileInBackground(urls.front().toLocalFile());
}

}  // namespace bd
