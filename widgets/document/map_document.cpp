// SPDX-License-Identifier: MIT
#include "widgets/document/map_document.h"

#include <QCoreApplication>
#include <algorithm>
#include <set>

#include "planner/core/input_error.h"
#include "planner/registry/planner_registry.h"
#include "widgets/document/document_robot.h"
#include "widgets/document/change_parameter.h"
#include "widgets/document/clear_map.h"
#include "widgets/document/set_datum.h"
#include "widgets/document/move_marker.h"
#include "widgets/document/new_map.h"
#include "widgets/document/paint_cells.h"
#include "widgets/document/resize_map.h"

namespace bd {

Point2 clampToMap(const OccupancyGrid& map, Point2 p) {
  // Just inside the far border, so cellOf(p) is always a pixel of the map.
  const double maxX = std::max(0.0, map.width() - 1e-6), maxY = std::max(0.0, map.height() - 1e-6);
  return {std::clamp(p.x, 0.0, maxX), std::clamp(p.y, 0.0, maxY)};
}

MapDocument::MapDocument(QObject* parent)
    : QObject(parent), m_map(100, 100, 0.05), m_undoStack(new QUndoStack(this)) {
  m_start = {10.5, 89.5};
  m_goal = {89.5, 10.5};
  connect(m_undoStack, &QUndoStack::cleanChanged, this,
          [this](bool clean) { emit modifiedChanged(!clean); });
}

std::shared_ptr<const OccupancyGrid> MapDocument::snapshot() const {
  if (!m_snapshot)
    m_snapshot = std::make_shared<const OccupancyGrid>(m_map);
  return m_snapshot;
}

int MapDocument::blockSize() const {
  if (auto v = m_parameters.raw("block")) {
    try {
      return std::max(1, std::stoi(*v));
    } catch (const std::exception&) {
    }
  }
  return 10;
}

void MapDocument::setFilePath(const QString& path) {
  if (path == m_filePath)
    return;
  m_filePath = path;
  emit filePathChanged(path);
}

void MapDocument::load(OccupancyGrid map, Point2 start, Point2 goal, std::string plannerName,
                       ParameterSet parameters, const QString& filePath) {
  m_undoStack->clear();
  m_map = std::move(map);
  invalidateSnapshot();
  m_start = clampToMap(m_map, start);
  m_goal = clampToMap(m_map, goal);
  m_plannerName = std::move(plannerName);
  m_parameters = std::move(parameters);
  setFilePath(filePath);
  m_undoStack->setClean();
  emit mapReplaced();
  emit startGoalChanged();
  emit parametersChanged();
  emit modifiedChanged(false);
}

void MapDocument::paintCells(const std::vector<Cell>& cells, CellState state, int strokeId,
                             PaintTool tool) {
  std::vector<CellChange> changes;
  std::set<Cell> seen;
  for (const Cell& c : cells) {
    if (!m_map.inBounds(c) || m_map.state(c) == state || !seen.insert(c).second)
      continue;
    changes.push_back({c, m_map.state(c), state});
  }
  if (changes.empty())
    return;
  m_undoStack->push(new PaintCells(this, std::move(changes), strokeId, tool));
}

void MapDocument::moveStart(Point2 p, int dragId) {
  p = clampToMap(m_map, p);
  if (p == m_start)
    return;
  m_undoStack->push(new MoveMarker(this, MoveMarker::Marker::Start, m_start, p, dragId));
}

void MapDocument::moveGoal(Point2 p, int dragId) {
  p = clampToMap(m_map, p);
  if (p == m_goal)
    return;
  m_undoStack->push(new MoveMarker(this, MoveMarker::Marker::Goal, m_goal, p, dragId));
}

void MapDocument::changeParameter(const std::string& name, const std::string& value) {
  if (m_parameters.raw(name).value_or("") == value)
    return;
  m_undoStack->push(new ChangeParameter(this, name, value));
}

void MapDocument::changePlanner(const std::string& name, ParameterSet parameters) {
  if (name == m_plannerName && parameters == m_parameters)
    return;
  m_undoStack->push(new ChangeParameter(this, name, std::move(parameters)));
}

void MapDocument::changeRobot(ParameterSet parameters) {
  if (parameters == m_parameters)
    return;
  ParameterSpecs specs;
  if (auto planner = makePlanner(m_plannerName))
    specs = planner->parameters();
  const DocumentRobot robot = robotOf(specs, parameters);
  auto* command = new ChangeParameter(this, m_plannerName, std::move(parameters));
  command->setTextFn([robot] {
    return QCoreApplication::translate("Undo Commands", "Change Robot to %1")
        .arg(robotDisplayName(robot));
  });
  m_undoStack->push(command);
}

void MapDocument::retranslateCommands() {
  bd::retranslateCommands(*m_undoStack);
}

void MapDocument::resizeMap(int width, int height) {
  if (width < 1 || height < 1)
    throw InputError("map size must be at least 1 x 1");
  if (width == m_map.width() && height == m_map.height())
    return;
  m_undoStack->push(new ResizeMap(this, width, height));
}

void MapDocument::setDatum(std::optional<GeoDatum> datum) {
  if (datum)
    datum = validatedDatum(*datum, "datum");
  if (datum == m_map.datum())
    return;
  m_undoStack->push(new SetDatum(this, datum));
}

void MapDocument::applyDatum(const std::optional<GeoDatum>& datum) {
  m_map.setDatum(datum);
  invalidateSnapshot();
  emit datumChanged();
}

void MapDocument::clearMap() {
  m_undoStack->push(new ClearMap(this));
}

void MapDocument::newMap(int width, int height, double resolution) {
  if (width < 1 || height < 1)
    throw InputError("map size must be at least 1 x 1");
  if (!(resolution > 0))
    throw InputError("resolution must be positive");
  m_undoStack->push(new NewMap(this, width, height, resolution));
}

void MapDocument::applyCells(const std::vector<CellChange>& changes, bool forward) {
  if (changes.empty())
    return;
  int x0 = changes.front().cell.col, x1 = x0, y0 = changes.front().cell.row, y1 = y0;
  for (const auto& c : changes) {
    m_map.setState(c.cell, forward ? c.after : c.before);
    x0 = std::min(x0, c.cell.col), x1 = std::max(x1, c.cell.col);
    y0 = std::min(y0, c.cell.row), y1 = std::max(y1, c.cell.row);
  }
  invalidateSnapshot();
  emit cellsChanged(QRect(QPoint(x0, y0), QPoint(x1, y1)));
}

void MapDocument::applyStart(Point2 p) {
  m_start = p;
  emit startGoalChanged();
}

void MapDocument::applyGoal(Point2 p) {
  m_goal = p;
  emit startGoalChanged();
}

void MapDocument::applyParameters(const std::string& plannerName, const ParameterSet& parameters) {
  m_plannerName = plannerName;
  m_parameters = parameters;
  emit parametersChanged();
}

void MapDocument::applyMap(const OccupancyGrid& map, Point2 start, Point2 goal) {
  m_map = map;
  invalidateSnapshot();
  m_start = start;
  m_goal = goal;
  emit mapReplaced();
  emit startGoalChanged();
}

}  // namespace bd
