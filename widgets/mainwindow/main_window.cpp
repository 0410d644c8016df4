// SPDX-License-Identifier: MIT
#include "widgets/mainwindow/main_window.h"

#include <QProgressBar>

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileInfo>
#include <QKeySequence>
#include <QLabel>
#include <QMenuBar>
#include <QSettings>
#include <QStatusBar>
#include <QToolBar>
#include <QUndoStack>
#include <QUndoView>
#include <cmath>

#include "planner/registry/planner_registry.h"
#include "planner/tracking/robot_profile.h"
#include "planner/core/input_error.h"
#include "planner/core/robot_footprint.h"
#include "widgets/canvas/map_canvas.h"
#include "widgets/compare/compare_dock.h"
#include "widgets/document/map_document.h"
#include "widgets/fieldview/fill_explorer_dock.h"
#include "widgets/mainwindow/about_dialog.h"
#include "widgets/mainwindow/app_icons.h"
#include "widgets/mainwindow/default_paths.h"
#include "widgets/common/prompter.h"
#include "widgets/mainwindow/shortcuts_dialog.h"
#include "widgets/mainwindow/translation.h"
#include "widgets/panels/parameters_panel.h"
#include "widgets/panels/tools_panel.h"
#include "widgets/planning/plan_controller.h"
#include "widgets/planning/plan_progress_bar.h"
#include "widgets/planning/plan_summary.h"
#include "widgets/robot/robot_panel.h"
#include "widgets/tools/brush_tool.h"
#include "widgets/tools/bucket_fill_tool.h"
#include "widgets/tools/ellipse_tool.h"
#include "widgets/tools/eraser_tool.h"
#include "widgets/tools/line_tool.h"
#include "widgets/tools/marker_tool.h"
#include "widgets/tools/polygon_tool.h"
#include "widgets/tools/rectangle_tool.h"
#include "widgets/tracking/tracking_panel.h"

namespace bd {

MainWindow::MainWindow() : MainWindow(Options{}) {}

MainWindow::MainWindow(Options options)
    : m_options(std::move(options)),
      m_document(new MapDocument(this)),
      m_toolSettings(std::make_unique<ToolSettings>()),
      m_planner(std::make_unique<PlanController>(m_options.plannerFactory)) {
  if (m_options.prompter) {
    m_prompter = m_options.prompter;
  } else {
    m_ownPrompter = std::make_unique<MessageBoxPrompter>();
    m_prompter = m_ownPrompter.get();
  }
  setObjectName(QStringLiteral("MainWindow"));
  setAcceptDrops(true);
  setDockOptions(AnimatedDocks | AllowTabbedDocks);
  const auto names = plannerNames();
  if (!names.empty()) {
    // The application's robot is the P3-DX its Tracking panel simulates and its link drives
    // (the README says why the command line's is a point).
    ParameterSet robot;
    if (auto planner = makePlanner(names.front()))
      applyRobot(pioneer3dxProfile(), planner->parameters(), robot);
    m_document->applyParameters(names.front(), robot);
  }

  m_canvas = new MapCanvas(m_document, this);
  m_canvas->setLayoutDirection(Qt::LeftToRight);  // a map's x runs to the right in every language
  setCentralWidget(m_canvas);
  createTools();
  createActions();
  createDocks();
  createMenus();
  createStatusBar();
  setWindowIcon(applicationIcon());
  applyActionIcons(this);

  connect(m_document, &MapDocument::cellsChanged, this, &MainWindow::requestLivePlan);
  connect(m_document, &MapDocument::startGoalChanged, this, &MainWindow::requestLivePlan);
  connect(m_document, &MapDocument::parametersChanged, this, &MainWindow::requestLivePlan);
  connect(m_document, &MapDocument::mapReplaced, this, [this] {
    const auto& map = m_document->map();
    const bool small = static_cast<long>(map.width()) * map.height() <= m_options.liveMaxCells;
    m_liveMode = m_liveWanted && small;
    m_slowLivePlans = 0;
    {
      const QSignalBlocker block(m_liveAction);
      m_liveAction->setChecked(m_liveMode);
    }
    if (m_liveWanted && !small)
      statusBar()->showMessage(
          tr("Maps larger than %1 x %1 re-plan when you release the mouse; press F5 to plan.")
              .arg(static_cast<int>(std::sqrt(m_options.liveMaxCells))),
          8000);
    plan();  // a newly opened map shows its plan at once, whatever its size
  });
  connect(m_canvas, &MapCanvas::editFinished, this, &MainWindow::planOnRelease);
  connect(m_document, &MapDocument::filePathChanged, this, &MainWindow::updateTitle);
  connect(m_document, &MapDocument::modifiedChanged, this, &MainWindow::updateTitle);
  connect(m_planner.get(), &PlanController::resultReady, this, &MainWindow::onPlanResult);
  connect(m_planner.get(), &PlanController::busyChanged, this, [this](bool busy) {
    m_canvas->setBusy(busy);
    m_cancelAction->setEnabled(busy);
    if (busy) {
      m_progress->restart();
      m_progressDelay.start();
    } else {
      m_progressDelay.stop();
      m_progress->hide();
    }
  });
  connect(m_planner.get(), &PlanController::progressChanged, this,
          [this](quint64, int done, int total, const QString& phase) {
            m_progress->setProgress(done, total, phase);
          });
  connect(m_planner.get(), &PlanController::started, this, [this] { m_progress->restart(); });
  m_progressDelay.setSingleShot(true);
  m_progressDelay.setInterval(300);
  connect(&m_progressDelay, &QTimer::timeout, this, [this] {
    m_progress->show();
    m_planLabel->setText(tr("Planning..."));
  });

  connect(&m_autosaveTimer, &QTimer::timeout, this, &MainWindow::autosave);
  m_autosaveTimer.start(m_options.autosaveMs);

  resize(1400, 900);
  if (m_options.restoreSettings)
    readSettings();
  selectTool(QStringLiteral("brush"));
  updateTitle();
}

MainWindow::~MainWindow() {
  m_planner->cancel();
}

// ---- tools ---------------------------------------------------------------------------------

void MainWindow::createTools() {
  m_tools = {new BrushTool(this),      new EraserTool(this),      new LineTool(this),
             new RectangleTool(this),  new EllipseTool(this),     new PolygonTool(this),
             new BucketFillTool(this), new StartMarkerTool(this), new GoalMarkerTool(this)};
  m_toolGroup = new QActionGroup(this);
  for (AbstractTool* tool : m_tools) {
    tool->setDocument(m_document);
    tool->setSettings(m_toolSettings.get());
    auto* action = new QAction(m_toolGroup);
    action->setObjectName(QStringLiteral("tool_") + tool->id());
    action->setCheckable(true);
    action->setShortcut(tool->shortcut());
    m_texts.bind([action, tool] {
      action->setText(tool->name());
      action->setToolTip(QStringLiteral("%1 (%2)").arg(
          tool->name(), tool->shortcut().toString(QKeySequence::NativeText)));
    });
    action->setData(tool->id());
    connect(action, &QAction::triggered, this, [this, id = tool->id()] { selectTool(id); });
  }
}

AbstractTool* MainWindow::toolById(const QString& id) const {
  for (AbstractTool* tool : m_tools)
    if (tool->id() == id)
      return tool;
  return nullptr;
}

void MainWindow::selectTool(const QString& id) {
  AbstractTool* tool = toolById(id);
  if (!tool)
    return;
  m_canvas->setTool(tool);
  for (QAction* action : m_toolGroup->actions())
    if (action->data().toString() == id)
      action->setChecked(true);
}

void MainWindow::setBrushSize(int size) {
  m_toolSettings->brushSize = size;
  if (m_toolsPanel && m_toolsPanel->brushSize() != size)
    m_toolsPanel->setBrushSize(size);
  m_canvas->update();
}

// ---- actions and menus ---------------------------------------------------------------------

QAction* MainWindow::makeAction(const TextFn& text, const QKeySequence& key, const QString& name) {
  auto* action = new QAction(this);
  action->setShortcut(key);
  action->setObjectName(name);
  m_texts.bind([action, text] { action->setText(text()); });
  return action;
}

QAction* MainWindow::addMenuAction(QMenu* menu, const TextFn& text, const QKeySequence& key) {
  QAction* action = menu->addAction(QString());
  action->setShortcut(key);
  m_texts.bind([action, text] { action->setText(text()); });
  return action;
}

QMenu* MainWindow::addMenu(QMenu* parent, const TextFn& title) {
  QMenu* menu = parent ? parent->addMenu(QString()) : menuBar()->addMenu(QString());
  m_texts.bind([menu, title] { menu->setTitle(title()); });
  return menu;
}

void MainWindow::createActions() {
  m_planAction = makeAction([] { return tr("&Plan"); }, Qt::Key_F5, QStringLiteral("plan"));
  connect(m_planAction, &QAction::triggered, this, &MainWindow::plan);
  m_cancelAction =
      makeAction([] { return tr("&Cancel"); }, Qt::Key_Escape, QStringLiteral("cancel"));
  m_cancelAction->setEnabled(false);
  connect(m_cancelAction, &QAction::triggered, this, &MainWindow::cancelPlan);
  m_liveAction = makeAction([] { return tr("&Live Mode"); }, QKeySequence(Qt::CTRL | Qt::Key_L),
                            QStringLiteral("live"));
  m_liveAction->setCheckable(true);
  m_liveAction->setChecked(m_liveMode);
  m_texts.bind(
      [this] { m_liveAction->setToolTip(tr("Re-plan while you drag the markers or draw")); });
  connect(m_liveAction, &QAction::toggled, this, [this](bool on) {
    m_liveWanted = on;
    setLiveMode(on);
  });
  m_saveAction = makeAction([] { return tr("&Save"); }, QKeySequence::Save, QStringLiteral("save"));
  connect(m_saveAction, &QAction::triggered, this, &MainWindow::save);
}

void MainWindow::createMenus() {
  QMenu* file = addMenu(nullptr, [] { return tr("&File"); });
  connect(addMenuAction(
              file, [] { return tr("&New Map..."); }, QKeySequence::New),
          &QAction::triggered, this, &MainWindow::newMapWithDialog);
  connect(addMenuAction(
              file, [] { return tr("&Open..."); }, QKeySequence::Open),
          &QAction::triggered, this, &MainWindow::openWithDialog);
  m_recentMenu = addMenu(file, [] { return tr("Open &Recent"); });
  connect(addMenuAction(file, [] { return tr("Open &Default Map"); }), &QAction::triggered, this,
          [this] {
            if (maybeSave())
              openDefaultMap();
          });
  addExampleMenu(addMenu(file, [] { return tr("Open &Example"); }), [this](const QString& path) {
    if (maybeSave())
      openFileInBackground(path);
  });
  file->addSeparator();
  file->addAction(m_saveAction);
  connect(addMenuAction(
              file, [] { return tr("Save &As..."); }, QKeySequence::SaveAs),
          &QAction::triggered, this, &MainWindow::saveAsWithDialog);
  file->addSeparator();
  connect(addMenuAction(file, [] { return tr("Export &Path..."); }), &QAction::triggered, this,
          &MainWindow::exportPathWithDialog);
  connect(addMenuAction(file, [] { return tr("Export &Image..."); }), &QAction::triggered, this,
          &MainWindow::exportCanvasWithDialog);
  connect(addMenuAction(file, [] { return tr("Export &View..."); }), &QAction::triggered, this,
          &MainWindow::exportFillViewWithDialog);
  file->addSeparator();
  connect(addMenuAction(
              file, [] { return tr("&Quit"); }, QKeySequence::Quit),
          &QAction::triggered, this, &QWidget::close);

  QMenu* edit = addMenu(nullptr, [] { return tr("&Edit"); });
  QAction* undo = createUndoRedoAction(true);
  QAction* redo = createUndoRedoAction(false);
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  connect(addMenuAction(edit, [] { return tr("Re&size Map..."); }), &QAction::triggered, this,
          &MainWindow::resizeMapWithDialog);
  connect(addMenuAction(edit, [] { return tr("&Clear Map"); }), &QAction::triggered, m_document,
          &MapDocument::clearMap);
  connect(addMenuAction(edit, [] { return tr("Geodetic &Datum..."); }), &QAction::triggered, this,
          &MainWindow::editDatumWithDialog);
  edit->addSeparator();
  auto* smaller = addMenuAction(
      edit, [] { return tr("Smaller Brush"); }, QKeySequence(Qt::Key_BracketLeft));
  connect(smaller, &QAction::triggered, this,
          [this] { setBrushSize(std::max(1, m_toolSettings->brushSize - 1)); });
  auto* larger = addMenuAction(
      edit, [] { return tr("Larger Brush"); }, QKeySequence(Qt::Key_BracketRight));
  connect(larger, &QAction::triggered, this,
          [this] { setBrushSize(std::min(64, m_toolSettings->brushSize + 1)); });

  QMenu* tools = addMenu(nullptr, [] { return tr("&Tools"); });
  tools->addActions(m_toolGroup->actions());

  m_viewMenu = addMenu(nullptr, [] { return tr("&View"); });
  connect(addMenuAction(
              m_viewMenu, [] { return tr("Zoom &In"); }, QKeySequence::ZoomIn),
          &QAction::triggered, this, [this] { m_canvas->setZoom(m_canvas->zoom() * 1.25); });
  connect(addMenuAction(
              m_viewMenu, [] { return tr("Zoom &Out"); }, QKeySequence::ZoomOut),
          &QAction::triggered, this, [this] { m_canvas->setZoom(m_canvas->zoom() / 1.25); });
  connect(addMenuAction(
              m_viewMenu, [] { return tr("&Fit to Window"); }, QKeySequence(Qt::CTRL | Qt::Key_0)),
          &QAction::triggered, m_canvas, &MapCanvas::fitToWindow);
  connect(
      addMenuAction(
          m_viewMenu, [] { return tr("&Actual Size (1:1)"); }, QKeySequence(Qt::CTRL | Qt::Key_1)),
      &QAction::triggered, m_canvas, &MapCanvas::actualSize);
  m_viewMenu->addSeparator();
  QAction* pixelGrid = addMenuAction(
      m_viewMenu, [] { return tr("&Pixel Grid"); }, QKeySequence(Qt::CTRL | Qt::Key_G));
  pixelGrid->setObjectName(QStringLiteral("pixelGrid"));
  pixelGrid->setCheckable(true);
  pixelGrid->setChecked(m_canvas->pixelGridVisible());
  connect(pixelGrid, &QAction::toggled, m_canvas, &MapCanvas::setPixelGridVisible);
  QAction* blockGrid = addMenuAction(
      m_viewMenu, [] { return tr("&Block Grid"); }, QKeySequence(Qt::CTRL | Qt::Key_B));
  blockGrid->setObjectName(QStringLiteral("blockGrid"));
  blockGrid->setCheckable(true);
  blockGrid->setChecked(m_canvas->blockGridVisible());
  connect(blockGrid, &QAction::toggled, m_canvas, &MapCanvas::setBlockGridVisible);
  m_viewMenu->addSeparator();

  QMenu* planMenu = addMenu(nullptr, [] { return tr("&Plan"); });
  planMenu->addAction(m_planAction);
  planMenu->addAction(m_cancelAction);
  planMenu->addAction(m_liveAction);

  QToolBar* bar = addToolBar(QString());
  m_texts.bind([bar] { bar->setWindowTitle(tr("Main")); });
  bar->setObjectName(QStringLiteral("mainToolBar"));
  bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  bar->addAction(undo);
  bar->addAction(redo);
  bar->addSeparator();
  bar->addAction(m_planAction);
  bar->addAction(m_cancelAction);
  bar->addAction(m_liveAction);
  bar->addSeparator();
  bar->addAction(pixelGrid);
  bar->addAction(blockGrid);
  bar->addSeparator();
  QAction* emergency = m_robotPanel->emergencyStopAction();
  bar->addAction(emergency);
  addAction(emergency);  // its shortcut works with the toolbar hidden too
  if (QWidget* button = bar->widgetForAction(emergency)) {
    button->setObjectName(QStringLiteral("emergencyToolButton"));
    button->setStyleSheet(QStringLiteral(
        "QToolButton { background: #c62828; color: white; font-weight: bold; padding: 2px 8px;"
        " border-radius: 3px; } QToolButton:disabled { background: #d9a3a3; color: #f4e6e6; }"));
  }
  m_viewMenu->addAction(bar->toggleViewAction());
  for (QDockWidget* dock : findChildren<QDockWidget*>())
    m_viewMenu->addAction(dock->toggleViewAction());
  m_viewMenu->addSeparator();
  createLanguageMenu(addMenu(m_viewMenu, [] { return tr("&Language"); }));
  createHelpMenu();
  updateRecentMenu();
}

QAction* MainWindow::createUndoRedoAction(bool undo) {
  QUndoStack* stack = m_document->undoStack();
  auto* action = new QAction(this);
  action->setObjectName(undo ? QStringLiteral("undo") : QStringLiteral("redo"));
  action->setShortcut(undo ? QKeySequence::Undo : QKeySequence::Redo);
  connect(action, &QAction::triggered, stack, undo ? &QUndoStack::undo : &QUndoStack::redo);
  // Like QUndoStack::createUndoAction, but its prefix follows the language.
  auto update = [action, stack, undo] {
    const QString command = undo ? stack->undoText() : stack->redoText();
    const QString prefix = undo ? tr("&Undo") : tr("&Redo");
    action->setText(command.isEmpty() ? prefix : QStringLiteral("%1 %2").arg(prefix, command));
    action->setEnabled(undo ? stack->canUndo() : stack->canRedo());
  };
  connect(stack, undo ? &QUndoStack::undoTextChanged : &QUndoStack::redoTextChanged, action,
          update);
  connect(stack, undo ? &QUndoStack::canUndoChanged : &QUndoStack::canRedoChanged, action, update);
  m_texts.bind(update);
  return action;
}

void MainWindow::createLanguageMenu(QMenu* menu) {
  menu->setObjectName(QStringLiteral("languageMenu"));
  m_languageGroup = new QActionGroup(this);
  auto add = [this, menu](const QString& code, const TextFn& text) {
    QAction* action = addMenuAction(menu, text);
    action->setObjectName(QStringLiteral("language_") + (code.isEmpty() ? "system" : code));
    action->setCheckable(true);
    action->setData(code);
    m_languageGroup->addAction(action);
    connect(action, &QAction::triggered, this, [code] {
      setLanguage(code);
      storeLanguage(code);
    });
  };
  add(QString(), [] { return tr("System"); });
  menu->addSeparator();
  // Each language by its own name, so that it can be found whatever the window speaks now.
  for (const QString& code : offeredLanguages())
    add(code, [code] { return nativeLanguageName(code); });
  m_texts.bind([this] {
    for (QAction* action : m_languageGroup->actions())
      action->setChecked(action->data().toString() == chosenLanguage());
  });
}

void MainWindow::createHelpMenu() {
  QMenu* help = addMenu(nullptr, [] { return tr("&Help"); });
  QAction* shortcuts = addMenuAction(
      help, [] { return tr("&Keyboard Shortcuts"); }, QKeySequence(Qt::Key_F1));
  shortcuts->setObjectName(QStringLiteral("keyboardShortcuts"));
  connect(shortcuts, &QAction::triggered, this, [this] {
    ShortcutsDialog dialog(shortcutList(*this), this);
    dialog.exec();
  });
  help->addSeparator();
  QAction* about = addMenuAction(help, [] { return tr("&About Bulldozer Studio"); });
  about->setObjectName(QStringLiteral("about"));
  about->setMenuRole(QAction::AboutRole);
  connect(about, &QAction::triggered, this, [this] {
    AboutDialog dialog(this);
    dialog.exec();
  });
}

void MainWindow::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange)
    retranslateUi();
  QMainWindow::changeEvent(event);
}

void MainWindow::retranslateUi() {
  m_texts.retranslate();
  updateTitle();
  updateRecentMenu();
  m_cursorLabel->clear();
  m_blockLabel->clear();
  if (m_planner->isBusy())
    m_planLabel->setText(tr("Planning..."));
  else if (const auto& plan = m_canvas->plan())
    showPlanStatus(*plan);
  showDocumentRobot();  // the Robot panel names the robot in the language of the moment
  m_canvas->update();   // the failure banner is drawn in the language of the moment
}

void MainWindow::showZoom(double zoom) {
  m_zoomLabel->setText(tr("Zoom %L1%").arg(std::lround(zoom * 100)));
}

void MainWindow::showPlanStatus(const PlanResponse& response) {
  m_planLabel->setText(QStringLiteral("%1: %2").arg(QString::fromStdString(response.plannerName),
                                                    statusText(response)));
  // The planner's own words (English, with its numbers) for those who want the detail.
  m_planLabel->setToolTip(QString::fromStdString(response.result.message));
}

void MainWindow::createDocks() {
  auto* toolsDock = new QDockWidget(this);
  m_texts.bind([toolsDock] { toolsDock->setWindowTitle(tr("Tools")); });
  toolsDock->setObjectName(QStringLiteral("toolsDock"));
  m_toolsPanel = new ToolsPanel(m_toolGroup->actions(), toolsDock);
  connect(m_toolsPanel, &ToolsPanel::brushSizeChanged, this, &MainWindow::setBrushSize);
  toolsDock->setWidget(m_toolsPanel);
  addDockWidget(Qt::LeftDockWidgetArea, toolsDock);

  auto* parametersDock = new QDockWidget(this);
  m_texts.bind([parametersDock] { parametersDock->setWindowTitle(tr("Parameters")); });
  parametersDock->setObjectName(QStringLiteral("parametersDock"));
  m_parametersPanel = new ParametersPanel(m_document, parametersDock);
  parametersDock->setWidget(m_parametersPanel);
  addDockWidget(Qt::RightDockWidgetArea, parametersDock);

  auto* historyDock = new QDockWidget(this);
  m_texts.bind([historyDock] { historyDock->setWindowTitle(tr("History")); });
  historyDock->setObjectName(QStringLiteral("historyDock"));
  m_historyView = new QUndoView(m_document->undoStack(), historyDock);
  m_texts.bind([this] { m_historyView->setEmptyLabel(tr("<opened>")); });
  historyDock->setWidget(m_historyView);
  addDockWidget(Qt::RightDockWidgetArea, historyDock);

  auto* trackingDock = new QDockWidget(this);
  m_texts.bind([trackingDock] { trackingDock->setWindowTitle(tr("Tracking")); });
  trackingDock->setObjectName(QStringLiteral("trackingDock"));
  m_trackingPanel = new TrackingPanel(trackingDock);
  trackingDock->setWidget(m_trackingPanel);
  // The plots need room: the Tracking panel opens below the canvas on demand (View menu).
  addDockWidget(Qt::BottomDockWidgetArea, trackingDock);
  trackingDock->hide();
  resizeDocks({toolsDock, parametersDock}, {190, 320}, Qt::Horizontal);
  connect(m_trackingPanel, &TrackingPanel::drivenTrajectoryChanged, m_canvas,
          &MapCanvas::setDrivenTrajectory);
  // The Tracking panel follows the newest successful path, shortly after the plans settle and
  // only while it is visible.
  m_trackingUpdate.setSingleShot(true);
  m_trackingUpdate.setInterval(250);
  auto updateTracking = [this] {
    const auto& plan = m_canvas->plan();
    if (!m_trackingPanel->isVisible() || !plan || !plan->result.ok())
      return;
    if (plan->result.path == m_trackedPath)
      return;
    m_trackedPath = plan->result.path;
    try {
      m_trackingPanel->setRobotRadius(robotFootprint(plan->problem.parameters).radius);
    } catch (const InputError&) {
      m_trackingPanel->setRobotRadius(0.0);
    }
    m_trackingPanel->setProblem(*plan->problem.map, plan->result.path);
  };
  connect(&m_trackingUpdate, &QTimer::timeout, this, updateTracking);

  auto* fillDock = new FillExplorerDock(this);  // the fill step by step, on demand (View menu)
  addDockWidget(Qt::BottomDockWidgetArea, fillDock);
  tabifyDockWidget(trackingDock, fillDock);
  fillDock->hide();
  connect(this, &MainWindow::planShown, fillDock,
          [this, fillDock] { fillDock->setPlan(m_canvas->plan()); });
  // The dock's path-construction steps need a recorded plan: record while it is shown, and plan
  // again when it opens on a Bulldozer plan that did not record.
  connect(fillDock, &QDockWidget::visibilityChanged, this, [this](bool visible) {
    m_planner->setRecording(visible);
    const auto& shown = m_canvas->plan();
    if (visible && shown && shown->result.artifacts && !shown->result.artifacts->construction &&
        !m_planner->isBusy())
      plan();
  });
  // The planners side by side on the current map (issue 12), on demand (View menu).
  auto* compareDock =
      new CompareDock(m_document, m_canvas, m_prompter, m_options.plannerFactory, this);
  addDockWidget(Qt::BottomDockWidgetArea, compareDock);
  tabifyDockWidget(fillDock, compareDock);
  compareDock->hide();
  connect(trackingDock, &QDockWidget::visibilityChanged, this,
          [this, updateTracking](bool visible) {
            if (visible)
              QTimer::singleShot(0, this, updateTracking);
          });
  createRobotDock();
}

void MainWindow::createStatusBar() {
  m_cursorLabel = new QLabel(this);
  m_blockLabel = new QLabel(this);
  m_zoomLabel = new QLabel(this);
  m_planLabel = new QLabel(this);
  m_planLabel->setObjectName(QStringLiteral("planStatus"));
  m_progress = new PlanProgressBar(m_cancelAction, this);
  m_progress->hide();
  auto* opening = new QProgressBar(this);  // busy while a file is read (openFileInBackground)
  opening->setRange(0, 0);
  opening->setMaximumWidth(120);
  opening->hide();
  m_openingIndicator = opening;
  statusBar()->addPermanentWidget(m_openingIndicator);
  statusBar()->addWidget(m_cursorLabel);
  statusBar()->addWidget(m_blockLabel);
  statusBar()->addPermanentWidget(m_planLabel);
  statusBar()->addPermanentWidget(m_progress);
  statusBar()->addPermanentWidget(m_zoomLabel);
  connect(m_canvas, &MapCanvas::cursorMoved, this, &MainWindow::onCursorMoved);
  connect(m_canvas, &MapCanvas::cursorLeft, this, [this] {
    m_cursorLabel->clear();
    m_blockLabel->clear();
  });
  connect(m_canvas, &MapCanvas::zoomChanged, this, &MainWindow::showZoom);
  m_texts.bind([this] { showZoom(m_canvas->zoom()); });
}

void MainWindow::onCursorMoved(Point2 p, bool inside) {
  if (!inside) {
    m_cursorLabel->setText(tr("outside the map"));
    m_blockLabel->clear();
    return;
  }
  const OccupancyGrid& map = m_document->map();
  const Point2 w = map.toWorld(p);
  const Cell c = cellOf(p);
  m_cursorLabel->setText(tr("px (%L1, %L2)  world (%L3, %L4) m")
                             .arg(c.col)
                             .arg(c.row)
                             .arg(w.x, 0, 'f', 2)
                             .arg(w.y, 0, 'f', 2));
  const auto& plan = m_canvas->plan();
  const BulldozerArtifacts* field =
      plan && plan->result.artifacts && m_document->isSnapshot(plan->problem.map)
          ? plan->result.artifacts.get()
          : nullptr;
  if (!field || !field->field.inBounds(c)) {
    const int s = m_document->blockSize();
    const int cols = (map.width() + s - 1) / s;
    m_blockLabel->setText(tr("block %L1").arg((c.row / s) * cols + c.col / s + 1));
    return;
  }
  const int block = field->blocks.blockAt(p);
  const int node = field->blocks.nodeAt(p);  // its part, when a wall cuts the block
  QString text = node != block ? tr("block %L1 (part node %L2)").arg(block).arg(node)
                               : tr("block %L1").arg(block);
  if (block > 0) {
    const double before = field->blocks.value(node);
    const double after = node - 1 < static_cast<int>(field->fill.values.size())
                             ? field->fill.values[node - 1]
                             : before;
    text += after != before
                ? tr(" value %L1 (filled %L2)").arg(before, 0, 'f', 2).arg(after, 0, 'f', 2)
                : tr(" value %L1").arg(before, 0, 'f', 2);
  }
  text += tr("  potential %L1").arg(field->field.at(c), 0, 'f', 2);
  m_blockLabel->setText(text);
}

// ---- planning ------------------------------------------------------------------------------

void MainWindow::setLiveMode(bool on) {
  m_liveMode = on;
  m_slowLivePlans = 0;
  if (m_liveAction && m_liveAction->isChecked() != on) {
    const QSignalBlocker block(m_liveAction);
    m_liveAction->setChecked(on);
  }
  if (on)
    requestLivePlan();
}

void MainWindow::requestLivePlan() {
  if (m_liveMode)
    plan();
  else
    m_changedSincePlan = true;
}

void MainWindow::planOnRelease() {
  if (plansOnRelease() && m_changedSincePlan)
    plan();
}

// A live re-plan slower than liveMaxMs, liveSlowPlans times in a row, turns live mode into
// on-release (the result of each one would arrive after the mouse had moved on).
void MainWindow::checkLiveSpeed(const PlanResponse& response) {
  if (!m_liveMode || response.result.status == PlanStatus::Cancelled)
    return;
  m_slowLivePlans = response.wallMs >= m_options.liveMaxMs ? m_slowLivePlans + 1 : 0;
  if (m_slowLivePlans < m_options.liveSlowPlans)
    return;
  m_slowLivePlans = 0;
  m_liveMode = false;
  {
    const QSignalBlocker block(m_liveAction);
    m_liveAction->setChecked(false);
  }
  statusBar()->showMessage(
      tr("Re-plans take %1 ms: live mode now re-plans when you release the mouse (Ctrl+L turns "
         "it back on).")
          .arg(std::lround(response.wallMs)),
      10000);
}

void MainWindow::plan() {
  m_changedSincePlan = false;
  Problem problem{m_document->snapshot(), m_document->start(), m_document->goal(),
                  m_document->parameters()};
  m_planner->request(m_document->plannerName(), std::move(problem));
}

void MainWindow::cancelPlan() {
  if (AbstractTool* tool = m_canvas->tool())
    tool->cancel();
  m_planner->cancel();
}

void MainWindow::onPlanResult(const PlanResponse& response) {
  checkLiveSpeed(response);
  m_canvas->setPlan(response);
  if (response.result.ok())
    m_trackingUpdate.start();  // debounced: live mode plans many times a second
  showPlanStatus(response);
  sendReplannedPath(response);
  emit planShown(response.result.ok());
}

// ---- settings ------------------------------------------------------------------------------

void MainWindow::readSettings() {
  QSettings settings;
  restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
  restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
  m_lastDirectory = settings.value(QStringLiteral("files/lastDirectory")).toString();
  m_recentFiles = settings.value(QStringLiteral("files/recent")).toStringList();
  m_liveWanted = settings.value(QStringLiteral("plan/live"), true).toBool();
  setBrushSize(settings.value(QStringLiteral("tools/brushSize"), 1).toInt());
  // The planner and its parameters as last used; a scenario file brings its own.
  const std::string planner =
      settings.value(QStringLiteral("plan/planner")).toString().toStdString();
  if (!planner.empty()) {
    std::map<std::string, std::string> values;
    const QVariantMap stored = settings.value(QStringLiteral("plan/parameters")).toMap();
    for (auto it = stored.begin(); it != stored.end(); ++it)
      values[it.key().toStdString()] = it.value().toString().toStdString();
    if (auto p = makePlanner(planner); p && !validate(p->parameters(), ParameterSet(values)))
      m_document->applyParameters(planner, ParameterSet(values));
  }
  m_canvas->setPixelGridVisible(settings.value(QStringLiteral("view/pixelGrid"), true).toBool());
  m_canvas->setBlockGridVisible(settings.value(QStringLiteral("view/blockGrid"), true).toBool());
  for (QAction* a : m_viewMenu->actions()) {
    if (a->objectName() == QLatin1String("pixelGrid"))
      a->setChecked(m_canvas->pixelGridVisible());
    if (a->objectName() == QLatin1String("blockGrid"))
      a->setChecked(m_canvas->blockGridVisible());
  }
  updateRecentMenu();
}

void MainWindow::writeSettings() {
  if (!m_options.restoreSettings)
    return;
  QSettings settings;
  settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
  settings.setValue(QStringLiteral("window/state"), saveState());
  settings.setValue(QStringLiteral("files/lastDirectory"), m_lastDirectory);
  settings.setValue(QStringLiteral("files/recent"), m_recentFiles);
  settings.setValue(QStringLiteral("plan/live"), m_liveWanted);
  settings.setValue(QStringLiteral("tools/brushSize"), m_toolSettings->brushSize);
  settings.setValue(QStringLiteral("view/pixelGrid"), m_canvas->pixelGridVisible());
  settings.setValue(QStringLiteral("view/blockGrid"), m_canvas->blockGridVisible());
  settings.setValue(QStringLiteral("plan/planner"),
                    QString::fromStdString(m_document->plannerName()));
  QVariantMap parameters;
  for (const auto& [name, value] : m_document->parameters().values())
    parameters.insert(QString::fromStdString(name), QString::fromStdString(value));
  settings.setValue(QStringLiteral("plan/parameters"), parameters);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!maybeSave()) {
    event->ignore();
    return;
  }
  writeSettings();
  m_planner->cancel();
  clearRecovery();
  event->accept();
}

void MainWindow::error(const QString& title, const QString& text) {
  m_prompter->showError(this, title, text);
}

void MainWindow::updateTitle() {
  const QString path = m_document->filePath();
  const QString name = path.isEmpty() ? tr("Untitled") : QFileInfo(path).fileName();
  setWindowTitle(
      QStringLiteral("%1%2 - Bulldozer Studio").arg(name, m_document->isModified() ? "*" : ""));
}

}  // namespace bd
