// SPDX-License-Identifier: MIT
#include "planner/paths/line_of_sight.h"
#include "planner/bulldozer/detour_window.h"
#include "planner/bulldozer/stages.h"

namespace bd {
namespace {

enum class Joined { Straight, Detour, Stopped, NoPath };

void appendStraight(Result& result, Point2 b) {
  result.path.push_back(b);
  result.segmentKinds.push_back(SegmentKind::Straight);
}

// The window's search for the recording (the expanded pixels themselves are recorded by the
// search).
DetourWindow recordedWindow(const CellWindow& window, const GridDijkstra::Search& search,
                            double boundOutside, std::vector<Cell> expanded) {
  DetourWindow w;
  w.window = window;
  w.outcome = search.outcome;
  w.cost = search.cost;
  w.boundOutside = boundOutside;
  w.expanded = std::move(expanded);
  w.expandedCount = search.expanded;
  return w;
}

// Joins a to b (the path ends at a): straight when the segment is free and keeps the clearance,
// else by the shortest 8-connected detour, searched in windows that grow until no path leaving
// the window could be shorter.
// `expanded`: the pixels the detour searches expanded, and those their bounds on leaving did.
struct Expanded {
  double searches = 0;
  double bounds = 0;
};

Joined joinSegment(PipelineState& s, int segment, Point2 a, Point2 b, Expanded* expanded) {
  const OccupancyGrid& map = s.map();
  const ClearanceCost& cost = *s.cost;
  const bool straightFree = segmentFree(map, a, b);
  if (straightFree && cost.comfortable(a, b)) {
    appendStraight(s.result, b);
    return Joined::Straight;
  }
  DetourRecord* record = nullptr;
  if (s.record) {
    record = &s.record->detours.emplace_back();
    record->segment = segment;
    record->from = a;
    record->to = b;
  }
  const BlockGrid& blocks = s.artifacts->blocks;
  const Cell ca = cellOf(a), cb = cellOf(b);
  const Point2 sa = centreOf(ca), sb = centreOf(cb);
  DetourWindows windows(blocks.rect(blocks.blockAt(a)), blocks.rect(blocks.blockAt(b)),
                        s.settings.detourMargin * s.settings.blockSize, map.width(), map.height());
  std::vector<Cell> cells;
  GridDijkstra::ExpansionRecorder recorder{&cells, DetourWindow::kMaxExpandedRecorded};
  for (;;) {
    const CellWindow& window = windows.window();
    cells.clear();
    const auto search = s.dijkstra.shortestPath(
        map, ca, cb, window, s.stop, GridDijkstra::Guide::Octile,
        cost.active() ? &cost.weights() : nullptr, record ? &recorder : nullptr);
    expanded->searches += static_cast<double>(search.expanded);
    expanded->bounds += static_cast<double>(search.boundExpanded);
    if (search.outcome == GridDijkstra::Outcome::Stopped)
      return Joined::Stopped;
    const bool whole = windows.whole();
    const bool found = search.outcome == GridDijkstra::Outcome::Found;
    // Two lower bounds on a path that leaves the window: the Euclidean one by reflection, and
    // the search's own (grid_dijkstra.cpp), which counts the clearance weights paid inside it.
    const double bound =
        std::max(costBoundOutside(window, map.width(), map.height(), sa, sb), search.leaveBound);
    if (record)
      record->windows.push_back(recordedWindow(window, search, bound, std::move(cells)));
    if (found && (whole || search.cost < bound - 1e-9)) {
      Path detour{a};
      for (std::size_t k = 1; k + 1 < search.cells.size(); ++k)
        detour.push_back(centreOf(search.cells[k]));
      detour.push_back(b);
      // Free but short of clearance: straight when no detour has less to pay.
      if (straightFree && cost.segment(a, b) <= cost.path(detour)) {
        appendStraight(s.result, b);
        if (record) {
          record->keptStraight = true;
          record->detour = {a, b};
          record->rejected = std::move(detour);
        }
        return Joined::Straight;
      }
      for (std::size_t k = 1; k < detour.size(); ++k) {
        s.result.path.push_back(detour[k]);
        s.result.segmentKinds.push_back(SegmentKind::Detour);
      }
      if (record)
        record->detour = std::move(detour);
      return Joined::Detour;
    }
    if (whole)  // cannot happen: start and goal share a free component
      return Joined::NoPath;
    windows.grow(found, search.cost, sa, sb);
  }
}

}  // namespace

StageOutcome detoursStage(PipelineState& s) {
  Path waypoints{s.problem.start};
  waypoints.insert(waypoints.end(), s.result.keyPoints.begin(), s.result.keyPoints.end());
  waypoints.push_back(s.problem.goal);
  if (s.stuck)
    s.result.diagnostics["fallback"] = 1;  // the last segment (to the goal) is a detour
  if (s.record)
    s.record->joined = waypoints;
  s.result.path.push_back(s.problem.start);
  int detours = 0;
  Expanded detourExpanded;
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    if (s.stop.shouldStop())
      return s.stopped();
    switch (
        joinSegment(s, static_cast<int>(i - 1), waypoints[i - 1], waypoints[i], &detourExpanded)) {
      case Joined::Straight:
        break;
      case Joined::Detour:
        ++detours;
        break;
      case Joined::Stopped:
        return s.stopped();
      case Joined::NoPath:
        return s.finish(PlanStatus::NoPath, "no detour found between two points of the path");
    }
  }
  s.result.diagnostics["detours"] = detours;
  // How much of the joined path the detours make (a descent that skips blocks shows here, before
  // the shortcuts and the taut path straighten it).
  double detourLength = 0.0;
  for (std::size_t k = 0; k + 1 < s.result.path.size(); ++k)
    if (s.result.segmentKinds[k] == SegmentKind::Detour)
      detourLength += distance(s.result.path[k], s.result.path[k + 1]);
  s.result.diagnostics["detour_length_px"] = detourLength;
  s.result.diagnostics["detoured_length_px"] = pathLength(s.result.path);
  s.result.diagnostics["detour_expanded"] = detourExpanded.searches;
  s.result.diagnostics["detour_bound_expanded"] = detourExpanded.bounds;
  if (s.record)
    s.record->detoured = s.result.path;
  if (s.stop.shouldStop())
    return s.stopped();
  return StageOutcome::Continue;
}

}  // namespace bd
