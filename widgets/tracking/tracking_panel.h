// SPDX-License-Identifier: MIT
// The Tracking panel: follows the current path with a simulated robot under Kanayama's controller
// and shows how closely it went: X, Y and theta against the reference and their errors (the
// paper's figure), v and w against the robot's limits, the driven trajectory on the map, and the
// paper's error table. Plots and the per-step log can be exported.
//
// The plotting library stays inside the panel's .cpp files and tracking_panel_ui.h: nothing here
// names it.
#pragma once

#include <QString>
#include <QWidget>
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "planner/core/geometry.h"
#include "planner/core/occupancy_grid.h"
#include "planner/tracking/track_path.h"
#include "widgets/common/retranslator.h"
#include "widgets/threading/thread_inbox.h"
#include "widgets/threading/worker_thread.h"

class QTabWidget;
class QTableWidget;

namespace bd {

class TrackingPanel : public QWidget {
  Q_OBJECT

 public:
  enum class Figure { Tracking, Commands, Trajectory };

  explicit TrackingPanel(QWidget* parent = nullptr);
  ~TrackingPanel() override;

  // The map and the path (pixels) to follow next; clears the previous result.
  void setProblem(const OccupancyGrid& map, const Path& path);
  bool hasProblem() const { return m_path.size() >= 2; }
  // The planner's robot radius (m): the footprint the simulation uses instead of the profile's,
  // so the path is tracked by the robot it was planned for. 0 keeps the profile's.
  void setRobotRadius(double metres) { m_robotRadius = metres; }

  // The robot, controller and simulation settings the controls show.
  TrackingSetup setup() const;
  void setSetup(const TrackingSetup& setup);

  // The last run, if any.
  const TrackingRun* lastRun() const { return m_run ? &*m_run : nullptr; }
  QTableWidget* metricsTable() const { return m_table; }

  // What a real robot on the link drove (world frame, metres), drawn on the trajectory plot beside
  // the reference (before a run, the path itself is the reference); empty clears it.
  void setDrivenTrail(const std::vector<Point2>& world);
  int drivenTrailSize() const { return static_cast<int>(m_liveTrail.size()); }

  // Saves one figure as PNG or PDF (by the file's extension) / the log as CSV, atomically.
  // false and `error` set when it cannot.
  bool exportFigure(Figure figure, const QString& fileName, QString* error = nullptr) const;
  bool exportLog(const QString& fileName, QString* error = nullptr) const;

 public slots:
  // Runs the simulation on the current problem and waits for it; false (and failed()) on bad
  // input.
  bool run();
  // The same in a worker thread (what the Run button does): the panel stays responsive, shows
  // that it is simulating, and shows the result (finished() or failed()) when it arrives. A new
  // problem or a newer start() while one runs makes that run's result stale: it is dropped.
  void start();
  bool isRunning() const { return m_running; }

 signals:
  void finished();
  void failed(const QString& message);
  // The driven trajectory in the map's pixel frame, for drawing it on the map canvas.
  void drivenTrajectoryChanged(const bd::Path& pixels);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  // The summary line, kept as a function so that it follows the language.
  void setSummary(std::function<QString()> text);
  std::function<QString()> m_summary;

 private:
  Retranslator m_texts;  // the texts that follow the language
  struct Ui;
  // What one simulation gives: the run, or the reason it could not be made.
  struct Outcome {
    std::optional<TrackingRun> run;
    std::string error;
  };
  static Outcome simulate(const OccupancyGrid& map, const Path& path, const TrackingSetup& setup);
  QWidget* makeSettings();
  QTabWidget* makeFigures();
  void addMetrics(QTabWidget* tabs);
  bool present(Outcome outcome);
  void setRunning(bool running);
  void receive(quint64 generation, Outcome outcome);  // a run's outcome, in the GUI thread
  void showRun();
  void clearResult();
  void showLiveTrail();
  void onRunClicked();
  void onExportPlotsClicked();
  void onExportLogClicked();

  std::unique_ptr<Ui> m_ui;
  double m_robotRadius = 0.0;
  QTableWidget* m_table = nullptr;
  OccupancyGrid m_map;
  Path m_path;
  std::optional<TrackingRun> m_run;
  std::vector<Point2> m_liveTrail;  // world
  // Of the problem and the run in flight; the simulator reads it too, to skip a stale queued run.
  std::atomic<quint64> m_generation = 0;
  ThreadInbox m_inbox;  // the GUI thread's: the simulator posts its outcomes here
  WorkerThread m_simulator{QStringLiteral("tracking")};  // ends (destroyed) before m_inbox
  bool m_running = false;
  bool m_userRun = false;  // started by the button: a failure gets a dialog
};

}  // namespace bd
