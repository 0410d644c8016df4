// SPDX-License-Identifier: MIT
// Bulldozer Studio's main window: the canvas in the middle, docks for Tools, Parameters, History,
// Tracking, Fill and Robot, the status bar, menus, files, autosave, and the wiring of the plan
// session (the current plan and live mode: widgets/planning/plan_session.h) and of the robot link,
// which the window owns and hands to the Robot panel.
#pragma once

#include <QKeySequence>
#include <QList>
#include <QMainWindow>
#include <QPointer>
#include <QTimer>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "planner/core/geometry.h"
#include "planner/tracking/pose.h"
#include "widgets/common/retranslator.h"
#include "widgets/planning/plan_worker.h"

class QAction;
class QActionGroup;
class QLabel;
class QMenu;
class QUndoView;

namespace bd {

class AbstractTool;
class MapCanvas;
class MapDocument;
struct DocumentRobot;
class ParametersPanel;
class PlanController;
class PlanSession;
class PlanProgressBar;
class FileOpener;
class Prompter;
struct DocumentContents;
class RobotLink;
class RobotPanel;
class ToolsPanel;
class TrackingPanel;
struct ToolSettings;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  struct Options {
    Prompter* prompter = nullptr;        // nullptr: message boxes
    PlanWorker::Factory plannerFactory;  // empty: the planner registry
    QString recoveryDir;                 // empty: QStandardPaths::AppDataLocation
    bool restoreSettings = true;         // geometry, docks, recent files, parameters
    int autosaveMs = 60'000;
    // Live mode (issue #13) re-plans on every change for maps up to liveMaxCells while a re-plan
    // takes under liveMaxMs; above either it re-plans when a drag or stroke ends ("on release").
    int liveMaxCells = 1000 * 1000;
    double liveMaxMs = 50.0;
    int liveSlowPlans = 3;  // this many slow live re-plans in a row switch to on-release
  };

  MainWindow();
  explicit MainWindow(Options options);
  ~MainWindow() override;

  MapDocument* document() const { return m_document; }
  MapCanvas* canvas() const { return m_canvas; }
  PlanSession* planSession() const { return m_session.get(); }
  PlanController* planController() const;
  ParametersPanel* parametersPanel() const { return m_parametersPanel; }
  RobotPanel* robotPanel() const { return m_robotPanel; }
  RobotLink* robotLink() const { return m_robotLink.get(); }  // the window's; the panel drives it
  TrackingPanel* trackingPanel() const { return m_trackingPanel; }
  AbstractTool* toolById(const QString& id) const;
  void selectTool(const QString& id);
  void setBrushSize(int size);

  // Files. Each returns false when it failed or the user cancelled; errors went to the prompter.
  bool openFile(const QString& path);
  // The same, reading the file in a worker (the menus, recent files, drag and drop): the window
  // stays responsive, the status bar says what is being opened; errors in a dialog as openFile's.
  // false when another file is still being read.
  bool openFileInBackground(const QString& path);
  bool isOpening() const;
  bool saveTo(const QString& path);
  bool save();  // in place when the document is a scenario file, otherwise asks for a name
  // Where Save As starts: beside the document's file, unless it is a shipped example (then the
  // last folder the user opened from or saved to, else the documents folder).
  QString saveSuggestion() const;
  bool exportPath(const QString& path);    // .csv, .json or .yaml by extension
  bool exportCanvas(const QString& path);  // .png, .svg or .pdf by extension
  // Opens the default map (maps/map4.yaml); false when it cannot be found.
  bool openDefaultMap();

  // Recovery: the autosave file and what the window does with it.
  QString recoveryFile() const;
  bool writeRecoveryFile();
  // Asks (through the prompter) whether to restore a recovery file left by a crash.
  bool offerRecovery();
  void clearRecovery();  // a clean exit leaves no recovery file

  // The plan session's live mode (PlanSession::liveMode, plansOnRelease, setLiveMode, plan).
  bool liveMode() const;
  bool plansOnRelease() const;
  void setLiveMode(bool on);
  void plan();  // F5
  void cancelPlan();
  // Send path (the Robot panel): the shown plan's path to the connected robot, after a warning when
  // the document's robot is a point or larger than the radius the path was planned for. false
  // when nothing was sent (no path, no robot, or the user cancelled the warning).
  bool sendPathToRobot();
  void editDatumWithDialog();
  void askHowToRestart(const QString& question);
  void replanFromRobot();
  void sendReplannedPath(const PlanResponse& response);

 signals:
  void planShown(bool ok);  // a newest plan's result reached the canvas
  // openFileInBackground finished: `ok` when the file is shown now.
  void fileOpened(const QString& path, bool ok);

 protected:
  void changeEvent(QEvent* event) override;
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  using TextFn = std::function<QString()>;  // a text in the language of the moment (tr())
  QAction* makeAction(const TextFn& text, const QKeySequence& key, const QString& name);
  QAction* makeAction(const TextFn& text, QKeySequence::StandardKey key, const QString& name);
  QAction* addMenuAction(QMenu* menu, const TextFn& text, const QKeySequence& key = {});
  // A standard key: all the platform's keys for it (QKeySequence::keyBindings).
  QAction* addMenuAction(QMenu* menu, const TextFn& text, QKeySequence::StandardKey key);
  QMenu* addMenu(QMenu* parent, const TextFn& title);  // parent nullptr: the menu bar
  QAction* createUndoRedoAction(bool undo);
  void createEmergencyStopButton();
  void createLanguageMenu(QMenu* menu);
  void createHelpMenu();
  void retranslateUi();  // on QEvent::LanguageChange
  void showZoom(double zoom);
  void showPlanStatus(const struct PlanResponse& response);
  void createTools();
  void createActions();
  void createMenus();
  void createDocks();
  void createStatusBar();
  void createRobotDock();
  void showDocumentRobot();  // the document's robot in the Robot panel and on the canvas
  void showRobotSelector();  // the Parameters dock raised, its Robot selector focused
  QString footprintWarning(const DocumentRobot& robot, double plannedRadius) const;
  void readSettings();
  void writeSettings();

  bool maybeSave();  // asks about unsaved changes: true means go ahead
  // Shows what a file held (openFile, openFileInBackground); `path` as given.
  bool showOpened(const QString& path, DocumentContents contents);
  void reportOpenError(const QString& path, const QString& message);
  void openWithDialog();
  QString dialogFolder() const;  // the user's last folder, else the documents folder
  bool saveAsWithDialog();
  void exportPathWithDialog();
  void exportCanvasWithDialog();
  void exportFillViewWithDialog();  // the Fill dock's current tab (Blocks, Field 2-D or 3-D)
  void exportFillAnimationWithDialog();  // the Fill dock's steps as a GIF or an MP4
  void newMapWithDialog();
  void resizeMapWithDialog();
  // false (after an error through the prompter) above planner/map/map_limits.h's limits.
  bool mapSizeAllowed(int width, int height);
  void addRecentFile(const QString& path);
  void updateRecentMenu();
  void updateTitle();
  void error(const QString& title, const QString& text);

  void createPlanSession();  // the session's plans on the canvas, in the status bar, to the robot
  void onPlanResult(const struct PlanResponse& response);
  void showLiveMode(bool on);  // the Live Mode action's check, as the session applies it
  // Issue #26: the fixes a too-narrow plan offers (Robot: Point, a smaller robot) as buttons in
  // the canvas' banner, each an undoable robot change; none for other plans.
  void showRobotFixes(const struct PlanResponse& response);
  void onCursorMoved(struct Point2 pixel, bool inside);
  void autosave();

  Options m_options;
  Retranslator m_texts;
  std::unique_ptr<Prompter> m_ownPrompter;
  Prompter* m_prompter;
  MapDocument* m_document;
  MapCanvas* m_canvas;
  std::unique_ptr<ToolSettings> m_toolSettings;
  std::vector<AbstractTool*> m_tools;
  QActionGroup* m_toolGroup = nullptr;
  std::unique_ptr<PlanSession> m_session;
  FileOpener* m_opener = nullptr;
  QWidget* m_openingIndicator = nullptr;  // in the status bar while a file is read
  int m_undoIndexAtOpen = 0;              // to tell whether the user edited while it was read
  ParametersPanel* m_parametersPanel = nullptr;
  ToolsPanel* m_toolsPanel = nullptr;
  TrackingPanel* m_trackingPanel = nullptr;
  std::unique_ptr<RobotLink> m_robotLink;  // the panel is deleted first (~MainWindow)
  RobotPanel* m_robotPanel = nullptr;
  Path m_sendingPath;        // pixels, the path of the upload in flight
  std::optional<Pose2> m_robotPose;  // the robot's last reported pose (map frame)
  bool m_replanThenDrive = false;    // the next plan goes to the robot (re-plan from here)
  bool m_startAfterUpload = false;   // ... and starts once the robot holds it
  QTimer m_trailToTracking;  // the live trail reaches the tracking plot a few times a second
  Path m_trackedPath;
  QUndoView* m_historyView = nullptr;
  QMenu* m_recentMenu = nullptr;
  QMenu* m_viewMenu = nullptr;
  QStringList m_recentFiles;
  QString m_lastDirectory;
  bool m_isScenario = false;
  bool m_releaseAfterNextPlan = false;  // a map replaced the last: trim after its first plan
  QTimer m_autosaveTimer;
  int m_autosavedIndex = -1;  // undo index at the last autosave

  QActionGroup* m_languageGroup = nullptr;
  QAction* m_liveAction = nullptr;
  QAction* m_planAction = nullptr;
  QAction* m_cancelAction = nullptr;
  QAction* m_saveAction = nullptr;
  QLabel* m_cursorLabel = nullptr;
  QLabel* m_blockLabel = nullptr;
  QLabel* m_zoomLabel = nullptr;
  QLabel* m_planLabel = nullptr;
  PlanProgressBar* m_progress = nullptr;
  QTimer m_progressDelay;  // progress shows only for plans that take a while
  QList<QAction*> m_robotFixes;  // the banner's buttons' actions (showRobotFixes)
};

}  // namespace bd
