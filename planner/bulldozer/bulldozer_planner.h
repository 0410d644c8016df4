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

#include "planner/bulldozer/artifacts.h"
#include "planner/core/grid2d.h"
#include "planner/field/potential_field.h"
#include "planner/fill/fill.h"
#include "planner/paths/grid_dijkstra.h"
#include "planner/core/planner.h"
#include "planner/paths/problem_checks.h"

namespace bd {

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
  // Departures from the paper, each on by default; paperStages turns them all off.
  bool paperStages = false;
  bool taut = true;      // the taut-path stage after the shortcuts (stage_taut.cpp)
  bool corridor = true;  // the corridor check after the descent (stage_corridor.cpp)
  bool reroute = false;  // the taut stage re-routes short stretches by grid search (stage_taut.cpp)
  bool fallback = true;
  int detourMargin = 1;  // first detour window margin, in blocks
  FieldParameters field;

  static BulldozerSettings from(const ParameterSet& set);  // throws InputError
};

ParameterSpecs bulldozerParameterSpecs();

// The names of the planner's stages in the order they run (Result::timings' phases).
std::vector<std::string> bulldozerStageNames();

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

  // Shown the pipeline's state after every stage (not owned; nullptr: none).
  void setObserver(PipelineObserver* observer) { m_observer = observer; }

 private:
  MapCache& mapCache(const std::shared_ptr<const OccupancyGrid>& map,
                     const BulldozerSettings& settings, bool* reused);

  std::unique_ptr<MapCache> m_cache;
  GridDijkstra m_dijkstra;
  PipelineObserver* m_observer = nullptr;
};

}  // namespace bd
