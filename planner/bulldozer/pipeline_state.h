// SPDX-License-Identifier: MIT
// The one state the Bulldozer pipeline's stages (stages.h) work on, in order: each stage reads
// what the earlier ones left here and adds its own part. The planner's solve() and bulldoze() both
// run stages over it; an observer (a viewer) may look at it after every stage.
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "planner/fill/fill.h"
#include "planner/bulldozer/bulldozer_planner.h"
#include "planner/bulldozer/construction_record.h"
#include "planner/paths/grid_dijkstra.h"
#include "planner/bulldozer/map_cache.h"
#include "planner/bulldozer/phase_timer.h"
#include "planner/core/planner.h"
#include "planner/core/stop_condition.h"

namespace bd {

// What a stage says when it returns: go on with the next one, or the run ends here (the result's
// status and message are set).
enum class StageOutcome { Continue, Finished };

struct Stage;

struct PipelineState {
  // `stages`: the stages that will run over this state (Result::timings lists them, in order).
  PipelineState(const Problem& problem, const StopCondition& stop, GridDijkstra& dijkstra,
                std::span<const Stage> stages);

  // ---- Given
  std::span<const Stage> stages;
  const Problem& problem;
  const StopCondition& stop;
  GridDijkstra& dijkstra;  // its buffers outlive the run (the planner's)
  BulldozerSettings settings;
  FillOptions fillOptions;  // the planner's: fillOptionsFor(settings); bulldoze(): the caller's
  // The per-map cache for the problem's map and settings; `reused` says whether it was built
  // before. Asked once, by the inflate stage (or set directly: `cache`).
  std::function<MapCache&(bool* reused)> acquireCache;

  // ---- Built by the stages
  MapCache* cache = nullptr;            // inflate
  const ClearanceCost* cost = nullptr;  // inflate: the clearance beyond the radius as a cost
  double radiusPx = 0.0, wantPx = 0.0;  // inflate: the radius, the radius plus the clearance
  int component = 0;                    // inflate: the start's free component
  std::shared_ptr<BulldozerArtifacts> artifacts;  // field, blocks, fill, descent
  std::vector<double> blockValues;       // field: the potential's block means, for the blocks stage
  ConstructionRecord* record = nullptr;  // field: artifacts->construction when Problem::record
  bool stuck = false;                    // descent: it ended short of the goal's block
  // corridor: it switched by a margin small enough that the taut paths may rank the other way; the
  // taut stage then builds the path through the descent's blocks too and keeps the shorter.
  bool retryDescent = false;
  // corridor: with a clearance cost, the chain the corridor stage would have taken when it took one
  // that keeps the clearance instead; the taut stage builds through it too and keeps the shorter.
  std::vector<int> retryCorridor;
  Result result;               // every stage: timings, diagnostics; the path
  bool keepArtifacts = false;  // the run ended where the artifacts are worth showing
  PhaseTimer timer;
  const char* stage = "";  // the stage running now (runStages sets it)

  const OccupancyGrid& map() const { return *cache->planningMap(); }  // after the inflation
  // Ends the run: sets status and message (no path unless Success), the total time.
  StageOutcome finish(PlanStatus status, std::string message);
  // Ends the run because the stop condition fired (in the stage running now).
  StageOutcome stopped();
};

// Looks at the pipeline's state after every stage (for a viewer; normal planning has none).
class PipelineObserver {
 public:
  virtual ~PipelineObserver() = default;
  // After `stage` ran, whether the run goes on or ended in it (state.result.status says).
  virtual void stageDone(std::string_view stage, const PipelineState& state) = 0;
};

}  // namespace bd
