// SPDX-License-Identifier: MIT
// The Bulldozer planner: a potential field cut into blocks, local-minimum blocks backfilled with a
// ramp, block-by-block descent with Grey Wolf Optimization inside each block, Dijkstra detours
// around obstacles, straight-line shortcuts (the paper in shared/paper/bulldozer-paper.tex).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/blocks/block_grid.h"
#include "planner/core/grid2d.h"
#include "planner/field/potential_field.h"
#include "planner/fill/fill.h"
#include "planner/bulldozer/construction_record.h"
#include "planner/paths/grid_dijkstra.h"
#include "planner/core/planner.h"
#include "planner/paths/problem_checks.h"

namespace bd {

// Everything the pipeline built on its last run, for the GUI (field view, block view, trace
// player, path-construction stepper).
struct BulldozerArtifacts {
  std::shared_ptr<const OccupancyGrid> planningMap;  // after robot-radius inflation
  GoalField field;  // F = a*E + b*sum G, evaluated on demand (field.full() for every pixel)
  BlockGrid blocks;  // block means before the fill
  // The fill: fill.values (after the fill, index id - 1), its trace, the unreachable blocks and
  // where the literal ramp cycled, if it did.
  FillResult fill;
  std::vector<int> descent;  // block ids from the start's block to the goal's block
  int startBlock = 0;
  int goalBlock = 0;
  // How the path was built after the fill, when the planner was asked to record it.
  std::optional<ConstructionRecord> construction;
};

// All settings of one run, read from the ParameterSet (see bulldozerParameterSpecs for defaults).
struct BulldozerSettings {
  int blockSize = 10;
  FillStrategy fill = FillStrategy::PaperRamp;
  Connectivity connectivity = Connectivity::Free;
  std::string optimizer = "gwo";
  int population = 10;
  int iterations = 15;
  std::uint64_t seed = 1;
  double robotRadius = 0.0;  // metres
  double clearance = 0.0;    // metres beyond the radius, kept where the map has room
  bool shortcuts = true;
  bool fallback = true;
  int detourMargin = 1;  // first detour window margin, in blocks
  FieldParameters field;

  static BulldozerSettings from(const ParameterSet& set);  // throws InputError
};

ParameterSpecs bulldozerParameterSpecs();

class MapCache;
class PipelineObserver;

// Runs the pipeline's stages (planner/bulldozer/stages.h) in order over one state.
class BulldozerPlanner final : public Planner {
 public:
  BulldozerPlanner();
  ~BulldozerPlanner() override;

  std::string name() const override { return "bulldozer"; }
  std::string description() const override;
  ParameterSpecs parameters() const override { return bulldozerParameterSpecs(); }
  Result solve(const Problem& problem, const StopCondition& stop) override;

  // The last run's intermediate results; nullptr before the first run or when it stopped before
  // the field was built (invalid start or goal, NoPath).
  const BulldozerArtifacts* lastArtifacts() const { return m_artifacts.get(); }

  // On: the next runs fill lastArtifacts()->construction (for teaching). Off (the default):
  // nothing is recorded. The path is the same either way.
  void setRecording(bool on) { m_recording = on; }
  bool recording() const { return m_recording; }
  // Shown the pipeline's state after every stage (not owned; nullptr: none).
  void setObserver(PipelineObserver* observer) { m_observer = observer; }

 private:
  MapCache& mapCache(const std::shared_ptr<const OccupancyGrid>& map,
                     const BulldozerSettings& settings, bool* reused);

  std::unique_ptr<MapCache> m_cache;
  std::unique_ptr<BulldozerArtifacts> m_artifacts;
  GridDijkstra m_dijkstra;
  bool m_recording = false;
  PipelineObserver* m_observer = nullptr;
};

}  // namespace bd
