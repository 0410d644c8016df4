// SPDX-License-Identifier: MIT
// The edited scenario: an occupancy grid, start, goal, planner and parameters, with an undo stack.
// Every change goes through a QUndoCommand; the document emits one precise signal per kind of
// change.
#pragma once

#include <QObject>
#include <QRect>
#include <QString>
#include <QUndoStack>
#include <memory>
#include <string>
#include <vector>

#include "planner/core/geometry.h"
#include "planner/core/occupancy_grid.h"
#include "planner/core/parameters.h"
#include "widgets/document/paint_tool.h"

namespace bd {

// One cell's state before and after an edit.
struct CellChange {
  Cell cell;
  CellState before = CellState::Free;
  CellState after = CellState::Free;
};

class MapDocument : public QObject {
  Q_OBJECT

 public:
  explicit MapDocument(QObject* parent = nullptr);

  const OccupancyGrid& map() const { return m_map; }
  // An immutable copy shared with the planner; the same pointer until the cells change, so the
  // planner's per-map caches survive a moved start or goal.
  std::shared_ptr<const OccupancyGrid> snapshot() const;
  // Whether `map` is the current snapshot, without making one (a copy of a big map costs).
  bool isSnapshot(const std::shared_ptr<const OccupancyGrid>& map) const {
    return map && map == m_snapshot;
  }

  Point2 start() const { return m_start; }
  Point2 goal() const { return m_goal; }
  const std::string& plannerName() const { return m_plannerName; }
  const ParameterSet& parameters() const { return m_parameters; }
  // The block size shown by the canvas' block grid: the "block" parameter, or 10.
  int blockSize() const;

  QString filePath() const { return m_filePath; }
  void setFilePath(const QString& path);
  bool isModified() const { return !m_undoStack->isClean(); }
  void markSaved() { m_undoStack->setClean(); }
  QUndoStack* undoStack() const { return m_undoStack; }

  // Replaces everything without an undo step (opening a file, restoring a recovery file).
  void load(OccupancyGrid map, Point2 start, Point2 goal, std::string plannerName,
            ParameterSet parameters, const QString& filePath);

  // Edits, each pushed as one undo command. Consecutive calls with the same stroke id merge.
  int beginStroke() { return ++m_strokeCounter; }
  // Sets `cells` (outside the map is ignored) to `state`; does nothing when nothing would change.
  // `tool` names the edit in the History.
  void paintCells(const std::vector<Cell>& cells, CellState state, int strokeId,
                  PaintTool tool = PaintTool::Brush);
  void moveStart(Point2 p, int dragId = 0);
  void moveGoal(Point2 p, int dragId = 0);
  void changeParameter(const std::string& name, const std::string& value);
  void changePlanner(const std::string& name, ParameterSet parameters);
  // The robot's parameters (robot-radius, clearance) at once, one undo step named after it.
  // The robot is named in the language of the moment (robotDisplayName of what the parameters
  // describe), so its History entry follows a language change.
  void changeRobot(ParameterSet parameters);
  // The undo commands' texts in the language of the moment (the window calls it on a change).
  void retranslateCommands();
  void resizeMap(int width, int height);
  // Where the map lies on the Earth (nullopt: nowhere); does nothing when it would not change.
  void setDatum(std::optional<GeoDatum> datum);
  void clearMap();
  void newMap(int width, int height, double resolution);

  // Used by the undo commands only: apply a change and emit the matching signal.
  void applyCells(const std::vector<CellChange>& changes, bool forward);
  void applyStart(Point2 p);
  void applyGoal(Point2 p);
  void applyParameters(const std::string& plannerName, const ParameterSet& parameters);
  void applyMap(const OccupancyGrid& map, Point2 start, Point2 goal);
  void applyDatum(const std::optional<GeoDatum>& datum);

 signals:
  void cellsChanged(const QRect& region);  // in pixels
  void startGoalChanged();
  void parametersChanged();
  void mapReplaced();  // size or whole content changed
  void datumChanged();
  void filePathChanged(const QString& path);
  void modifiedChanged(bool modified);

 private:
  void invalidateSnapshot() { m_snapshot.reset(); }

  OccupancyGrid m_map;
  mutable std::shared_ptr<const OccupancyGrid> m_snapshot;
  Point2 m_start;
  Point2 m_goal;
  std::string m_plannerName;
  ParameterSet m_parameters;
  QString m_filePath;
  QUndoStack* m_undoStack;
  int m_strokeCounter = 0;
};

// Point p moved inside the map's bounds (a marker can never leave the map).
Point2 clampToMap(const OccupancyGrid& map, Point2 p);

}  // namespace bd
