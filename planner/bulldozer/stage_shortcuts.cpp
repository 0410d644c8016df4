// SPDX-License-Identifier: MIT
#include "planner/bulldozer/stages.h"
#include "planner/paths/shortcuts.h"

namespace bd {
namespace {

// The path's least clearance, where it is and whether it keeps the radius and the clearance
// (in the diagnostics, px; "clearance_met" 1 or 0).
void reportClearance(const ClearanceField& field, const Path& path, double radiusPx, double wantPx,
                     std::map<std::string, double>& diagnostics) {
  const ClearanceField::Lowest lowest = field.lowestAlong(path);
  diagnostics["min_clearance_px"] = lowest.px;
  diagnostics["min_clearance_x"] = lowest.where.x;
  diagnostics["min_clearance_y"] = lowest.where.y;
  diagnostics["radius_px"] = radiusPx;
  diagnostics["wanted_clearance_px"] = wantPx;
  diagnostics["clearance_met"] = lowest.px >= wantPx - 1e-6 ? 1 : 0;
}

}  // namespace

StageOutcome shortcutsStage(PipelineState& s) {
  Result& result = s.result;
  const ClearanceCost* cost = s.cost->active() ? s.cost : nullptr;
  if (s.settings.shortcuts)
    applyShortcuts(s.map(), result.path, &result.segmentKinds, s.stop, cost,
                   s.record ? &s.record->shortcuts : nullptr);
  if (s.stop.shouldStop())
    return s.stopped();
  if (s.settings.taut)
    return StageOutcome::Continue;
  return succeed(s);
}

StageOutcome succeed(PipelineState& s) {
  Result& result = s.result;
  result.diagnostics["waypoints"] = static_cast<double>(result.path.size());
  if (s.radiusPx > 0.0 || s.cost->active())
    reportClearance(s.cache->clearanceField(), result.path, s.radiusPx, s.wantPx,
                    result.diagnostics);
  s.keepArtifacts = true;
  return s.finish(PlanStatus::Success,
                  s.stuck
                      ? "path found; the block descent got stuck and a grid Dijkstra finished it"
                      : "path found");
}

}  // namespace bd
