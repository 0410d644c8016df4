// SPDX-License-Identifier: MIT
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "planner/bulldozer/corridor_homotopy.h"
#include "planner/bulldozer/stages.h"
#include "planner/paths/taut_path.h"

namespace bd {
namespace {

// --reroute (issue #25, random clutter): how many waypoints a re-routed stretch spans, how far
// apart stretches start, the margin round a stretch's box and the largest box searched (px^2).
constexpr std::size_t kRerouteSpan = 6;
constexpr std::size_t kRerouteStride = 3;
constexpr int kRerouteMarginPx = 2;
constexpr long kRerouteMaxArea = 1024;

// The box round path[k..e] grown by kRerouteMarginPx, on the map.
CellWindow stretchBox(const OccupancyGrid& map, const Path& path, std::size_t k, std::size_t e) {
  double x0 = path[k].x, y0 = path[k].y, x1 = x0, y1 = y0;
  for (std::size_t i = k + 1; i <= e; ++i) {
    x0 = std::min(x0, path[i].x);
    y0 = std::min(y0, path[i].y);
    x1 = std::max(x1, path[i].x);
    y1 = std::max(y1, path[i].y);
  }
  return {std::max(0, static_cast<int>(std::floor(x0)) - kRerouteMarginPx),
          std::max(0, static_cast<int>(std::floor(y0)) - kRerouteMarginPx),
          std::min(map.width(), static_cast<int>(std::floor(x1)) + 1 + kRerouteMarginPx),
          std::min(map.height(), static_cast<int>(std::floor(y1)) + 1 + kRerouteMarginPx)};
}

// Not in the paper, off by default (--reroute): a taut path keeps the class its turns fix, and in a
// clutter of small obstacles the GWO points and detours fix a long one (random512: 9 of 25 queries
// above the grid optimum). Each stretch of kRerouteSpan segments is replaced by the grid's shortest
// path between its ends inside its box, pulled taut, when that is shorter (another class, through
// the same boxes). Returns the stretches replaced.
int reroute(PipelineState& s, Path& path, std::vector<SegmentKind>& kinds, const TautCorners& c) {
  const OccupancyGrid& map = s.map();
  int replaced = 0;
  for (std::size_t k = 0; k + 2 < path.size() && !s.stop.shouldStop(); k += kRerouteStride) {
    const std::size_t e = std::min(path.size() - 1, k + kRerouteSpan);
    const CellWindow box = stretchBox(map, path, k, e);
    if (static_cast<long>(box.x1 - box.x0) * (box.y1 - box.y0) > kRerouteMaxArea)
      continue;  // a long stretch: open space, where a taut path rarely has a shorter class
    double before = 0.0;
    for (std::size_t i = k + 1; i <= e; ++i)
      before += distance(path[i - 1], path[i]);
    GridDijkstra::PointSearch search = s.dijkstra.shortestPath(map, path[k], path[e], box, s.stop);
    if (search.outcome != GridDijkstra::Outcome::Found || pathLength(search.path) > 1.5 * before)
      continue;  // (taut takes at most a factor sqrt 2 off a grid path)
    pullTaut(map, search.path, nullptr, s.stop, nullptr, c);
    if (pathLength(search.path) >= before - 1e-6)
      continue;
    SegmentKind kind = SegmentKind::Straight;
    for (std::size_t i = k; i < e; ++i)
      if (kinds[i] == SegmentKind::Detour)
        kind = SegmentKind::Detour;
    const auto from = path.begin() + static_cast<std::ptrdiff_t>(k);
    path.erase(from + 1, path.begin() + static_cast<std::ptrdiff_t>(e));
    path.insert(path.begin() + static_cast<std::ptrdiff_t>(k) + 1, search.path.begin() + 1,
                search.path.end() - 1);
    const auto kindsFrom = kinds.begin() + static_cast<std::ptrdiff_t>(k);
    kinds.erase(kindsFrom, kinds.begin() + static_cast<std::ptrdiff_t>(e));
    kinds.insert(kinds.begin() + static_cast<std::ptrdiff_t>(k), search.path.size() - 1, kind);
    ++replaced;
  }
  return replaced;
}

// The path pulled taut (the diagnostics and the record say by how much).
StageOutcome pull(PipelineState& s) {
  Result& result = s.result;
  if (s.record) {
    s.record->taut.ran = true;
    s.record->taut.before = result.path;
  }
  const bool comfort = s.cost->active();
  const TautCorners corners{&s.cache->corners(),
                            comfort ? &s.cache->comfortCorners(s.cost->wantPx()) : nullptr};
  const ClearanceCost* cost = comfort ? s.cost : nullptr;
  TautStats stats = pullTaut(s.map(), result.path, &result.segmentKinds, s.stop, cost, corners);
  if (s.settings.reroute && !cost) {
    const int replaced = reroute(s, result.path, result.segmentKinds, corners);
    result.diagnostics["taut_rerouted"] = replaced;
    if (replaced > 0) {
      const TautStats again =
          pullTaut(s.map(), result.path, &result.segmentKinds, s.stop, cost, corners);
      stats.moves += again.moves;
      stats.lengthAfter = again.lengthAfter;
    }
  }
  if (s.stop.shouldStop())
    return s.stopped();
  result.diagnostics["taut_moves"] = stats.moves;
  result.diagnostics["taut_rejected"] = stats.rejected;
  result.diagnostics["taut_gained_px"] = stats.lengthBefore - stats.lengthAfter;
  if (s.record) {
    TautRecord& t = s.record->taut;
    t.after = result.path;
    t.moves = stats.moves;
    t.lengthBefore = stats.lengthBefore;
    t.lengthAfter = stats.lengthAfter;
  }
  return StageOutcome::Continue;
}

// The corridor stage's choice undone when it did not pay: the path built again through `other`
// (the descent's blocks when empty; optimisation, detours, shortcuts, taut) and the shorter of the
// two kept, with its own record. `name`: the diagnostics' prefix. Continue whichever is kept;
// Finished only when stopped.
StageOutcome retryThrough(PipelineState& s, std::vector<int> other, const std::string& name) {
  BulldozerArtifacts& a = *s.artifacts;
  Result switched = s.result;
  std::optional<ConstructionRecord> switchedRecord;
  if (s.record) {
    switchedRecord = *s.record;
    ConstructionRecord fresh;
    fresh.descent = s.record->descent;  // the descent is the same; what was built after it is not
    *s.record = std::move(fresh);
  }
  std::vector<int> corridor = std::move(a.corridor);
  a.corridor = std::move(other);
  s.result.path.clear();
  s.result.segmentKinds.clear();
  s.result.keyPoints.clear();
  auto keepSwitched = [&] {
    s.result = std::move(switched);
    if (s.record)
      *s.record = std::move(*switchedRecord);
    a.corridor = std::move(corridor);
  };
  for (StageOutcome (*stage)(PipelineState&) : {optimisationStage, detoursStage, shortcutsStage}) {
    if (stage(s) == StageOutcome::Continue)
      continue;
    if (s.stop.shouldStop())
      return StageOutcome::Finished;
    keepSwitched();  // the other corridor failed (no detour found): the switched path stands
    s.result.diagnostics[name + "_undone"] = 0;
    return StageOutcome::Continue;
  }
  if (pull(s) == StageOutcome::Finished)
    return StageOutcome::Finished;
  const double otherPx = pathLength(s.result.path);
  const double switchedPx = pathLength(switched.path);
  const bool undo = otherPx < switchedPx - 1e-9;
  if (!undo)
    keepSwitched();
  s.result.diagnostics[name + "_undone"] = undo ? 1 : 0;
  const std::string otherKey =
      name == "corridor" ? "corridor_retry_descent_px" : name + "_retry_other_px";
  s.result.diagnostics[otherKey] = otherPx;
  s.result.diagnostics[name + "_retry_switched_px"] = switchedPx;
  return StageOutcome::Continue;
}

// Whether building the path through the descent's blocks can be left out: without a clearance cost
// the taut path is the shortest of its homotopy class, and when both corridors are one class with
// it (corridor_homotopy.h) the descent's corridor pulls taut onto the same path.
bool retryCannotPay(PipelineState& s) {
  if (s.cost->active())  // moves refused for the clearance: not the shortest of the class
    return false;
  const BulldozerArtifacts& a = *s.artifacts;
  return oneHomotopyClass(a.blocks, s.map(), a.corridor, a.descent, s.result.path,
                          s.cache->corridorBuffers().homotopy);
}

}  // namespace

// Not in the paper (issue #25): the shortcuts only delete waypoints, so a path bent round a
// waypoint the optimiser put beyond an obstacle stays bent. Pulled taut it touches the corners
// it goes round and is straight between them, in the corridor the descent chose.
StageOutcome tautStage(PipelineState& s) {
  if (pull(s) == StageOutcome::Finished)
    return StageOutcome::Finished;
  if (!s.retryCorridor.empty() &&
      retryThrough(s, s.retryCorridor, "corridor_comfort") == StageOutcome::Finished)
    return StageOutcome::Finished;
  if (s.retryDescent) {
    const bool skip = retryCannotPay(s);
    s.result.diagnostics["corridor_retry_skipped"] = skip ? 1 : 0;
    if (!skip && retryThrough(s, {}, "corridor") == StageOutcome::Finished)
      return StageOutcome::Finished;
  }
  return succeed(s);
}

}  // namespace bd
