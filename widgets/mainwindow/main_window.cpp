// SPDX-License-Identifier: MIT
// MainWindow: made and taken down; the tools, the docks and what each follows, the language.
// The rest lives beside it by job: main_window_menus.cpp, _status.cpp (the cursor read-out),
// _planning.cpp, _settings.cpp, _files.cpp, _recovery.cpp and _robot.cpp.
#include "widgets/mainwindow/main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileInfo>
#include <QKeySequence>
#include <QLabel>
#include <utility>
#include <QUndoView>

#include "planner/core/input_error.h"
#include "planner/core/robot_footprint.h"
#include "planner/registry/planner_registry.h"
#include "planner/tracking/robot_profile.h"
#include "widgets/canvas/map_canvas.h"
#include "widgets/compare/compare_dock.h"
#include "widgets/document/map_document.h"
#include "widgets/fieldview/fill_explorer_dock.h"
#include "widgets/mainwindow/action_keys.h"
#include "widgets/mainwindow/app_icons.h"
#include "widgets/mainwindow/dock_scroll_area.h"
#include "widgets/mainwindow/canvas_tooltips.h"
#include "widgets/common/prompter.h"
#include "widgets/common/release_memory.h"
#include "widgets/panels/parameters_panel.h"
#include "widgets/panels/tools_panel.h"
#include "widgets/planning/plan_controller.h"
#include "widgets/planning/plan_session.h"
#include "widgets/robot/robot_link.h"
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

namespace {

void scrollWhenCramped(QWidget* window, QDockWidget* dock) {
  QWidget* contents = dock->widget();
  if (!contents || qobject_cast<QAbstractScrollArea*>(contents))  // History scrolls itself
    return;
  auto* scroll = new DockScrollArea(window, dock);
  scroll->setObjectName(dock->objectName() + QStringLiteral("Scroll"));
  scroll->setContents(contents);
  dock->setWidget(scroll);
}

}  // namespace

MainWindow::MainWindow() : MainWindow(Options{}) {}

MainWindow::MainWindow(Options options)
    : m_options(std::move(options)),
      m_document(new MapDocument(this)),
      m_toolSettings(std::make_unique<ToolSettings>()) {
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
  // Made after the document has its robot: its plans follow the document's changes from here.
  m_session = std::make_unique<PlanSession>(
      m_document, m_options.plannerFactory,
      PlanSession::Policy{m_options.liveMaxCells, m_options.liveMaxMs, m_options.liveSlowPlans});
  createTools();
  createActions();
  createDocks();
  createMenus();
  createStatusBar();
  setWindowIcon(applicationIcon());
  applyActionIcons(this);

  createPlanSession();
  new CanvasToolTips(m_canvas, [this]() -> const PlanResponse* {
    const auto& plan = m_session->current();
    return plan ? &*plan : nullptr;
  });
  connect(m_document, &MapDocument::filePathChanged, this, &MainWindow::updateTitle);
  connect(m_document, &MapDocument::modifiedChanged, this, &MainWindow::updateTitle);

  connect(&m_autosaveTimer, &QTimer::timeout, this, &MainWindow::autosave);
  m_autosaveTimer.start(m_options.autosaveMs);

  resize(1400, 900);
  if (m_options.restoreSettings)
    readSettings();
  selectTool(QStringLiteral("brush"));
  updateTitle();
}

MainWindow::~MainWindow() {
  // Hidden while every member lives: the docks' visibility handlers read the plan session, which
  // QWidget's destructor (it hides a shown window) would have them read after it is gone (ASan:
  // a window destroyed with the Fill dock open).
  hide();
  m_session->cancel();
  delete m_robotPanel;  // before the link it talks to (m_robotLink goes with the members)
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
      action->setToolTip(withKeys(tool->name(), tool->shortcut()));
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

void MainWindow::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange)
    retranslateUi();
  QMainWindow::changeEvent(event);
}

void MainWindow::retranslateUi() {
  // The edits first: the Undo and Redo actions below read their texts.
  m_document->retranslateCommands();
  m_historyView->setStack(nullptr);  // the History view reads the texts again
  m_historyView->setStack(m_document->undoStack());
  m_texts.retranslate();
  updateTitle();
  updateRecentMenu();
  m_cursorLabel->clear();
  m_blockLabel->clear();
  if (m_session->controller()->isBusy())
    m_planLabel->setText(tr("Planning..."));
  else if (const auto& plan = m_session->current())
    showPlanStatus(*plan);
  if (const auto& plan = m_session->current())
    showRobotFixes(*plan);  // the buttons' texts in the language of the moment
  showDocumentRobot();  // the Robot panel names the robot in the language of the moment
  m_canvas->update();   // the failure banner is drawn in the language of the moment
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
  auto updateTracking = [this] {
    const auto& plan = m_session->current();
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
  connect(m_session.get(), &PlanSession::planSettled, this, updateTracking);
  // A map replaced another: its first plan drops the old map's caches (the worker's planner's
  // when it plans, the Fill dock's record after its debounce, the tracking map when settled);
  // a second later what they held goes back to the system (issue #26: 0.45 GB stayed).
  connect(m_document, &MapDocument::mapReplaced, this, [this] { m_releaseAfterNextPlan = true; });
  connect(this, &MainWindow::planShown, this, [this] {
    if (std::exchange(m_releaseAfterNextPlan, false))
      QTimer::singleShot(1000, this, [] { releaseFreedMemory(); });
  });

  auto* fillDock = new FillExplorerDock(this);  // the fill step by step, on demand (View menu)
  addDockWidget(Qt::BottomDockWidgetArea, fillDock);
  tabifyDockWidget(trackingDock, fillDock);
  fillDock->hide();
  connect(this, &MainWindow::planShown, fillDock,
          [this, fillDock] { fillDock->setPlan(m_session->current()); });
  // The dock's path-construction steps need a recorded plan: record while it is shown, and plan
  // again when it opens on a Bulldozer plan that did not record.
  connect(fillDock, &QDockWidget::visibilityChanged, this, [this](bool visible) {
    m_session->controller()->setRecording(visible);
    const auto& shown = m_session->current();
    if (visible && shown && shown->result.artifacts && !shown->result.artifacts->construction &&
        !m_session->controller()->isBusy())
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
  for (QDockWidget* dock : findChildren<QDockWidget*>())
    scrollWhenCramped(this, dock);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!maybeSave()) {
    event->ignore();
    return;
  }
  writeSettings();
  m_session->cancel();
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
