// SPDX-License-Identifier: MIT
#include "planner/bulldozer/bulldozer_planner.h"

#include <optional>
#include <span>
#include <string>

#include "planner/core/input_error.h"
#include "planner/core/robot_footprint.h"
#include "planner/bulldozer/map_cache.h"
#include "planner/bulldozer/stages.h"

namespace bd {

// ---- Parameters ------------------------------------------------------------------------------

ParameterSpecs bulldozerParameterSpecs() {
  using T = ParameterSpec::Type;
  const FieldParameters f;
  auto text = [](double v) {
    std::string s = std::to_string(v);
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.')
      s.pop_back();
    return s;
  };
  return {
      {"block", T::Int, 2, 500, "10", {}, "block size s in pixels"},
      {"fill",
       T::Choice,
       0,
       0,
       "paper",
       {"paper", "flood", "literal"},
       "backfill: paper (the paper's ramp, terminating), flood (Priority-Flood with epsilon) or "
       "literal (the published ramp taken literally: stops where it cycles)"},
      {"connectivity",
       T::Choice,
       0,
       0,
       "free",
       {"free", "geometric"},
       "block neighbours: free (joined by free space) or geometric (the paper's 8 neighbours)"},
      {"optimizer",
       T::Choice,
       0,
       0,
       "gwo",
       {"gwo", "pso", "ga", "abc", "exact"},
       "how the point inside each block is chosen"},
      {"population", T::Int, 1, 1000, "10", {}, "optimizer population (wolves, particles, ...)"},
      {"iterations", T::Int, 1, 10000, "15", {}, "optimizer iterations per block"},
      {"seed", T::Int, 0, 9007199254740991.0, "1", {}, "random seed: same seed, same path"},
      {"robot-radius", T::Double, 0, 100, "0", {}, "robot radius in metres (obstacles inflated)"},
      {"clearance",
       T::Double,
       0,
       100,
       "0",
       {},
       "metres beyond the robot radius the path keeps from obstacles where the map has room"},
      {"shortcuts", T::Bool, 0, 0, "true", {}, "drop waypoints whose neighbours see each other"},
      {"taut",
       T::Bool,
       0,
       0,
       "true",
       {},
       "after the shortcuts, pull the path taut around the obstacle corners in its own corridor "
       "(not in the paper)"},
      {"reroute",
       T::Bool,
       0,
       0,
       "false",
       {},
       "after the taut path, replace each stretch of six waypoints by the grid's shortest path "
       "between its ends in its box, pulled taut, when shorter: shorter paths in clutter, slower "
       "(not in the paper)"},
      {"corridor",
       T::Bool,
       0,
       0,
       "true",
       {},
       "after the descent, find a near-shortest chain of blocks (weighted A* on the block graph); "
       "when the descent's chain is more than 3% longer, build the path through that one instead, "
       "and when it is less than 10% longer, through both, keeping the shorter (not in the paper)"},
      {"stages",
       T::Choice,
       0,
       0,
       "full",
       {"full", "paper"},
       "full (the paper's stages, the corridor check and the taut path) or paper (exactly the "
       "paper's construction: "
       "no corridor check, no taut path, whatever --corridor and --taut say)"},
      {"fallback",
       T::Bool,
       0,
       0,
       "true",
       {},
       "if the block descent is stuck, finish with a grid Dijkstra (reported in diagnostics)"},
      {"detour-margin",
       T::Int,
       1,
       1000,
       "1",
       {},
       "first detour window margin in blocks (it grows until the detour is the shortest)"},
      {"attraction", T::Double, 0, 1e6, text(f.attraction), {}, "field: a, attraction per pixel"},
      {"repulsion",
       T::Double,
       0,
       1e9,
       text(f.repulsion),
       {},
       "field: b, height of one obstacle bump"},
      {"sigma",
       T::Double,
       0.1,
       1000,
       text(f.sigmaX),
       {},
       "field: Gaussian width sx = sy in pixels"},
  };
}

BulldozerSettings BulldozerSettings::from(const ParameterSet& set) {
  const ParameterSpecs specs = bulldozerParameterSpecs();
  if (auto problem = validate(specs, set))
    throw InputError(*problem);
  BulldozerSettings s;
  s.blockSize = getInt(specs, set, "block");
  s.fill = fillStrategyNamed(getChoice(specs, set, "fill"));
  s.connectivity = getChoice(specs, set, "connectivity") == "geometric" ? Connectivity::Geometric
                                                                        : Connectivity::Free;
  s.optimizer = getChoice(specs, set, "optimizer");
  s.population = getInt(specs, set, "population");
  s.iterations = getInt(specs, set, "iterations");
  s.seed = static_cast<std::uint64_t>(getDouble(specs, set, "seed"));
  const RobotFootprint footprint = robotFootprint(set);
  s.robotRadius = footprint.radius;
  s.clearance = footprint.clearance;
  s.shortcuts = getBool(specs, set, "shortcuts");
  s.paperStages = getChoice(specs, set, "stages") == "paper";
  s.taut = !s.paperStages && getBool(specs, set, "taut");
  s.reroute = s.taut && getBool(specs, set, "reroute");
  s.corridor = !s.paperStages && getBool(specs, set, "corridor");
  s.fallback = getBool(specs, set, "fallback");
  s.detourMargin = getInt(specs, set, "detour-margin");
  s.field.attraction = getDouble(specs, set, "attraction");
  s.field.repulsion = getDouble(specs, set, "repulsion");
  s.field.sigmaX = s.field.sigmaY = getDouble(specs, set, "sigma");
  return s;
}

std::vector<std::string> bulldozerStageNames() {
  std::vector<std::string> names;
  for (const Stage& stage : kBulldozerStages)
    names.push_back(stage.name);
  return names;
}

BulldozerPlanner::BulldozerPlanner() = default;
BulldozerPlanner::~BulldozerPlanner() = default;

std::string BulldozerPlanner::description() const {
  return "Potential field in blocks, local minima backfilled with a ramp, block descent with Grey "
         "Wolf Optimization, Dijkstra detours and shortcuts.\n"
         "The Bulldozer technique (shared/paper/bulldozer-paper.tex).";
}

// Everything that depends only on the map, the robot radius and the repulsion is kept for the
// next run on the same map.
MapCache& BulldozerPlanner::mapCache(const std::shared_ptr<const OccupancyGrid>& map,
                                     const BulldozerSettings& settings, bool* reused) {
  *reused = m_cache && m_cache->matches(map, settings);
  if (!*reused)
    m_cache = std::make_unique<MapCache>(map, settings.robotRadius, settings.field);
  return *m_cache;
}

Result BulldozerPlanner::solve(const Problem& problem, const StopCondition& stop) {
  // The settings first: they choose the stage list (--stages paper runs the paper's).
  BulldozerSettings settings;
  std::optional<std::string> invalid;
  try {
    settings = BulldozerSettings::from(problem.parameters);
  } catch (const InputError& e) {
    invalid = e.what();
  }
  PipelineState state(problem, stop, m_dijkstra,
                      settings.paperStages ? std::span<const Stage>(kPaperStages)
                                           : std::span<const Stage>(kBulldozerStages));
  if (invalid) {
    state.finish(PlanStatus::InvalidParameters, *invalid);
    return std::move(state.result);
  }
  state.settings = settings;
  if (!problem.map || problem.map->width() == 0 || problem.map->height() == 0) {
    state.finish(PlanStatus::InvalidParameters, "the problem has no map");
    return std::move(state.result);
  }
  state.fillOptions = fillOptionsFor(state.settings.fill, state.settings.field);
  state.acquireCache = [&](bool* reused) -> MapCache& {
    return mapCache(problem.map, state.settings, reused);
  };

  runStages(state, m_observer);

  if (state.keepArtifacts)
    state.result.artifacts = std::move(state.artifacts);
  return std::move(state.result);
}

}  // namespace bd
