// SPDX-License-Identifier: MIT
#include "planner/planning/bulldozer_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "planner/blocks/block_descent.h"
#include "planner/core/input_error.h"
#include "planner/optimizers/optimizer.h"
#include "planner/planning/clearance_cost.h"
#include "planner/planning/line_of_sight.h"
#include "planner/planning/narrow_passage.h"
#include "planner/planning/shortcuts.h"

namespace bd {

namespace {

using Clock = std::chrono::steady_clock;

double msBetween(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

// The phases in the order the pipeline runs them; every result lists all of them (0 when skipped).
constexpr const char* kPhases[] = {"inflate", "field",        "blocks",  "fill",
                                   "descent", "optimisation", "detours", "shortcuts"};

class PhaseTimer {
 public:
  PhaseTimer(Result& result, const StopCondition& stop) : m_result(result), m_stop(stop) {
    for (const char* p : kPhases)
      m_result.timings.push_back({p, 0.0});
  }
  // Adds the time since the last call (or construction) to `phase`, reports it done.
  void lap(const char* phase) {
    const auto now = Clock::now();
    for (std::size_t k = 0; k < m_result.timings.size(); ++k)
      if (m_result.timings[k].phase == phase) {
        m_result.timings[k].ms += msBetween(m_last, now);
        m_stop.reportProgress({static_cast<int>(k) + 1, static_cast<int>(std::size(kPhases)), phase});
      }
    m_last = now;
  }
  void finish() { m_result.totalMs = msBetween(m_start, Clock::now()); }

 private:
  Result& m_result;
  const StopCondition& m_stop;
  Clock::time_point m_start = Clock::now();
  Clock::time_point m_last = m_start;
};

PlanStatus stopStatus(const StopCondition& stop) {
  return stop.reason() == StopCondition::Reason::Cancelled ? PlanStatus::Cancelled
                                                           : PlanStatus::Timeout;
}

const char* stopMessage(const StopCondition& stop) {
  return stop.reason() == StopCondition::Reason::Cancelled ? "cancelled by the user"
                                                           : "the time limit was reached";
}

// A lower bound on the cost of any path from s to t that leaves the window: the shortest way from
// s to t touching a line just outside one of the window's sides (reflection of t across it),
// Euclidean, so below the 8-connected cost. Infinity when the window is the whole map.
double costBoundOutside(const CellWindow& w, int width, int height, Point2 s, Point2 t) {
  double bound = std::numeric_limits<double>::infinity();
  auto viaVertical = [&](double x) { return distance(s, {2 * x - t.x, t.y}); };
  auto viaHorizontal = [&](double y) { return distance(s, {t.x, 2 * y - t.y}); };
  if (w.x0 > 0)
    bound = std::min(bound, viaVertical(w.x0 - 0.5));
  if (w.x1 < width)
    bound = std::min(bound, viaVertical(w.x1 + 0.5));
  if (w.y0 > 0)
    bound = std::min(bound, viaHorizontal(w.y0 - 0.5));
  if (w.y1 < height)
    bound = std::min(bound, viaHorizontal(w.y1 + 0.5));
  return bound;
}

// Marks in `reached` (row-major over the window u = the union's bounding box) the free pixels of
// blocks r and p reachable from `from` by 8-connected steps without corner cutting that stay in
// the two blocks (the side pixels of a diagonal step may lie outside them, as where two diagonal
// blocks meet at a corner).
void reachableInBlocks(const OccupancyGrid& map, const BlockGrid::Rect& r, const BlockGrid::Rect& p,
                       const CellWindow& u, Cell from, std::vector<std::uint8_t>& reached) {
  const int uw = u.x1 - u.x0, uh = u.y1 - u.y0;
  auto inUnion = [&](int x, int y) {
    const bool inR = x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1;
    const bool inP = x >= p.x0 && x < p.x1 && y >= p.y0 && y < p.y1;
    return (inR || inP) && map.isFree(x, y);
  };
  reached.assign(static_cast<std::size_t>(uw) * uh, 0);
  std::vector<int> stack{(from.row - u.y0) * uw + (from.col - u.x0)};
  reached[stack.back()] = 1;
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    const int x = u.x0 + i % uw, y = u.y0 + i / uw;
    const int nx[8] = {x - 1, x + 1, x, x, x - 1, x + 1, x - 1, x + 1};
    const int ny[8] = {y, y, y - 1, y + 1, y - 1, y - 1, y + 1, y + 1};
    for (int n = 0; n < 8; ++n) {
      if (nx[n] < u.x0 || ny[n] < u.y0 || nx[n] >= u.x1 || ny[n] >= u.y1 || !inUnion(nx[n], ny[n]))
        continue;
      if (n >= 4 && (!map.isFree(nx[n], y) || !map.isFree(x, ny[n])))
        continue;
      std::uint8_t& seen = reached[(ny[n] - u.y0) * uw + (nx[n] - u.x0)];
      if (seen)
        continue;
      seen = 1;
      stack.push_back((ny[n] - u.y0) * uw + (nx[n] - u.x0));
    }
  }
}

// The largest clearance (px) a block part offers, up to wantPx.
template <typename InPart>
double partClearance(const BlockGrid::Rect& r, InPart inPart, const ClearanceField& field,
                     double wantPx) {
  double best = 0.0;
  for (int y = r.y0; y < r.y1 && best < wantPx; ++y)
    for (int x = r.x0; x < r.x1 && best < wantPx; ++x)
      if (inPart(Cell{x, y}))
        best = std::max(best, field.ofPixel(Cell{x, y}));
  return std::min(best, wantPx);
}

std::string tooNarrowMessage(const NarrowPassage& n, double radiusMetres,
                             const OccupancyGrid& map) {
  char text[256];
  std::snprintf(text, sizeof text,
                "too narrow for the robot: the narrowest passage on the way, at (%.1f, %.1f), is "
                "%.3f m wide; a robot of radius %.3f m needs %.3f m (and the grid up to one pixel, "
                "%.3f m, more)",
                n.where.x, n.where.y, n.widthPx * map.resolution(), radiusMetres, 2 * radiusMetres,
                map.resolution());
  return text;
}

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
  s.robotRadius = getDouble(specs, set, "robot-radius");
  s.clearance = getDouble(specs, set, "clearance");
  s.shortcuts = getBool(specs, set, "shortcuts");
  s.fallback = getBool(specs, set, "fallback");
  s.detourMargin = getInt(specs, set, "detour-margin");
  s.field.attraction = getDouble(specs, set, "attraction");
  s.field.repulsion = getDouble(specs, set, "repulsion");
  s.field.sigmaX = s.field.sigmaY = getDouble(specs, set, "sigma");
  return s;
}

// ---- The per-map cache -------------------------------------------------------------------------

// Everything that depends only on the map, the robot radius and the repulsion (not on the goal).
struct BulldozerPlanner::MapCache {
  std::shared_ptr<const OccupancyGrid> map;  // held, so the key's address cannot be reused
  double robotRadius = 0.0;
  FieldParameters field;
  std::shared_ptr<const OccupancyGrid> planningMap;
  FreeComponents components;
  std::shared_ptr<const Grid2D<double>> repulsive;  // b * sum G, built when first needed
  std::vector<double> repulsiveMeans;  // its block means for repulsiveMeansBlockSize
  int repulsiveMeansBlockSize = 0;
  BlockGrid blocks;  // parts and connections for one block size and connectivity (values unused)

  // The repulsive field and its block means for block size s (per map, not per goal).
  const std::vector<double>& repulsiveBlockMeans(const FieldParameters& params, int s) {
    if (!repulsive)
      repulsive = std::make_shared<const Grid2D<double>>(repulsiveField(*map, params));
    if (repulsiveMeansBlockSize != s) {
      repulsiveMeans = blockMeans(*repulsive, s);
      repulsiveMeansBlockSize = s;
    }
    return repulsiveMeans;
  }
  std::unique_ptr<ClearanceField> clearance;  // of the map as it is, built when first needed
  ClearanceCost cost;                         // for cost.wantPx(), built when first needed

  const ClearanceField& clearanceField() {
    if (!clearance)
      clearance = std::make_unique<ClearanceField>(*map);
    return *clearance;
  }
  const ClearanceCost& clearanceCost(double wantPx) {
    if (cost.wantPx() != wantPx)
      cost = ClearanceCost(clearanceField(), wantPx);
    return cost;
  }

  bool matches(const std::shared_ptr<const OccupancyGrid>& m, const BulldozerSettings& s) const {
    return map == m && robotRadius == s.robotRadius && field.repulsion == s.field.repulsion &&
           field.sigmaX == s.field.sigmaX && field.sigmaY == s.field.sigmaY &&
           field.truncationSigmas == s.field.truncationSigmas;
  }
};

BulldozerPlanner::BulldozerPlanner() = default;
BulldozerPlanner::~BulldozerPlanner() = default;

std::string BulldozerPlanner::description() const {
  return "Potential field in blocks, local minima backfilled with a ramp, block descent with Grey "
         "Wolf Optimization, Dijkstra detours and shortcuts.\n"
         "The Bulldozer technique (shared/paper/bulldozer-paper.tex).";
}

BulldozerPlanner::MapCache& BulldozerPlanner::mapCache(
    const std::shared_ptr<const OccupancyGrid>& map, const BulldozerSettings& settings,
    bool* reused) {
  *reused = m_cache && m_cache->matches(map, settings);
  if (*reused)
    return *m_cache;
  auto cache = std::make_unique<MapCache>();
  cache->map = map;
  cache->robotRadius = settings.robotRadius;
  cache->field = settings.field;
  cache->planningMap =
      std::make_shared<const OccupancyGrid>(inflateForPlanning(*map, settings.robotRadius));
  cache->components = FreeComponents(*cache->planningMap);
  m_cache = std::move(cache);
  return *m_cache;
}

// ---- The pipeline ------------------------------------------------------------------------------

Result BulldozerPlanner::solve(const Problem& problem, const StopCondition& stop) {
  Result result;
  PhaseTimer timer(result, stop);
  m_artifacts.reset();
  auto finish = [&](PlanStatus status, std::string message) {
    result.status = status;
    result.message = std::move(message);
    if (status != PlanStatus::Success) {  // nothing of a path: the GUI draws the key points too
      result.path.clear();
      result.segmentKinds.clear();
      result.keyPoints.clear();
    }
    timer.finish();
    return result;
  };
  // Every phase checks the stop condition at least once, at its end, and its long loops inside.
  auto stopped = [&](const char* phase) {
    result.stoppedIn = phase;
    return finish(stopStatus(stop), stopMessage(stop));
  };

  BulldozerSettings settings;
  try {
    settings = BulldozerSettings::from(problem.parameters);
  } catch (const InputError& e) {
    return finish(PlanStatus::InvalidParameters, e.what());
  }
  if (!problem.map || problem.map->width() == 0 || problem.map->height() == 0)
    return finish(PlanStatus::InvalidParameters, "the problem has no map");
  if (stop.shouldStop())
    return stopped("inflate");

  // Inflation and free components (cached per map, radius and repulsion).
  bool reused = false;
  MapCache& cache = mapCache(problem.map, settings, &reused);
  const OccupancyGrid& map = *cache.planningMap;
  result.diagnostics["map_cached"] = reused ? 1 : 0;
  const double radiusPx = settings.robotRadius / problem.map->resolution();
  const double wantPx = (settings.robotRadius + settings.clearance) / problem.map->resolution();
  // The radius alone is the inflation's business: the cost only with a clearance beyond it.
  const ClearanceCost& cost = cache.clearanceCost(settings.clearance > 0.0 ? wantPx : 0.0);
  timer.lap("inflate");
  if (auto failure = checkEndpoints(map, problem.start, problem.goal, problem.map.get()))
    return finish(failure->status, failure->message);
  if (auto failure = checkConnected(cache.components, problem.start, problem.goal)) {
    if (radiusPx > 0.0) {
      result.narrowest = narrowestPassage(cache.clearanceField(), problem.start, problem.goal,
                                          radiusPx + 2.0, stop);
      if (stop.shouldStop())  // the search gave up: neither TooNarrow nor NoPath is known
        return stopped("inflate");
      if (result.narrowest)
        return finish(PlanStatus::TooNarrow,
                      tooNarrowMessage(*result.narrowest, settings.robotRadius, *problem.map));
    }
    return finish(failure->status, failure->message);
  }
  const int component = cache.components.label(problem.start);
  if (stop.shouldStop())
    return stopped("inflate");

  // Field: the repulsive part and its block means once per map; per goal only the block means of
  // the attraction (O(1) per block far from the goal, planner/field/distance_means.h), and the
  // optimizer's samples (samplePotential): no pass over every pixel.
  const std::vector<double>& repulsiveMeans =
      cache.repulsiveBlockMeans(settings.field, settings.blockSize);
  auto artifacts = std::make_unique<BulldozerArtifacts>();
  artifacts->planningMap = cache.planningMap;
  artifacts->field = GoalField{cache.repulsive, problem.goal, settings.field};
  const GoalField& field = artifacts->field;
  const std::vector<double> blockValues = blockPotentialMeans(
      repulsiveMeans, map.width(), map.height(), settings.blockSize, problem.goal, settings.field);
  timer.lap("field");
  if (stop.shouldStop())
    return stopped("field");

  // The blocks' parts and connections depend only on the map: built once, valued per goal.
  BlockGrid& cachedBlocks = cache.blocks;
  const bool blocksReused = cachedBlocks.blockSize() == settings.blockSize &&
                            cachedBlocks.connectivity() == settings.connectivity;
  if (!blocksReused)
    cachedBlocks = makeBlockTopology(map, settings.blockSize, settings.connectivity);
  artifacts->blocks = cachedBlocks.withBlockValues(blockValues);
  result.diagnostics["blocks_cached"] = blocksReused ? 1 : 0;
  const BlockGrid& blocks = artifacts->blocks;
  artifacts->startBlock = blocks.nodeAt(problem.start);
  artifacts->goalBlock = blocks.nodeAt(problem.goal);
  result.diagnostics["blocks"] = blocks.count();
  result.diagnostics["block_nodes"] = blocks.nodeCount();
  timer.lap("blocks");
  if (stop.shouldStop())
    return stopped("blocks");

  FillResult filled =
      fillBlocks(blocks, artifacts->goalBlock, fillOptionsFor(settings.fill, settings.field), stop);
  if (filled.stopped)
    return stopped("fill");
  artifacts->filledValues = std::move(filled.values);
  artifacts->fillTrace = std::move(filled.trace);
  artifacts->unreachableBlocks = std::move(filled.unreachable);
  artifacts->fillCycle = filled.cycle;
  result.diagnostics["fill_cycled"] = filled.cycle ? 1 : 0;
  result.diagnostics["fill_iterations"] = static_cast<double>(artifacts->fillTrace.size());
  result.diagnostics["unreachable_blocks"] =
      static_cast<double>(artifacts->unreachableBlocks.size());
  timer.lap("fill");

  // Whether a node holds pixels of the start's free component (the only nodes worth entering).
  // Free connectivity: every node a step reaches does (its connections are free steps). Geometric:
  // found lazily for the blocks the descent looks at: -1 unknown, 0 no, 1 yes.
  std::vector<signed char> holds(static_cast<std::size_t>(blocks.nodeCount()), -1);
  auto holdsComponent = [&](int id) {
    if (blocks.connectivity() == Connectivity::Free)
      return true;
    signed char& h = holds[id - 1];
    if (h < 0) {
      h = 0;
      const auto r = blocks.rect(id);
      for (int y = r.y0; y < r.y1 && !h; ++y)
        for (int x = r.x0; x < r.x1 && !h; ++x)
          h = cache.components.labels()(x, y) == component ? 1 : 0;
    }
    return h == 1;
  };

  // Descent: to the lowest connected neighbour, strictly downhill, until the goal's block.
  std::vector<int>& descent = artifacts->descent;
  descent = steepestDescent(
      artifacts->startBlock, artifacts->goalBlock, artifacts->filledValues,
      [&](int id) -> const std::vector<int>& { return blocks.neighbours(id); },
      [&](int id) { return blocks.passable(id) && holdsComponent(id); },
      [&] { return stop.shouldStop(); });
  if (stop.shouldStop())
    return stopped("descent");
  const bool stuck = descent.back() != artifacts->goalBlock;
  result.diagnostics["descent_blocks"] = static_cast<double>(descent.size());
  timer.lap("descent");

  if (stuck && !settings.fallback) {
    const auto r = blocks.rect(descent.back());
    result.trap = Point2{(r.x0 + r.x1) / 2.0, (r.y0 + r.y1) / 2.0};
    std::string why = "the block descent is stuck in block " +
                      std::to_string(blocks.blockOf(descent.back())) +
                      ": no connected neighbour is lower";
    if (const auto& c = artifacts->fillCycle)
      why += " (the literal ramp cycled at iteration " + std::to_string(c->iteration) +
             " on block " + std::to_string(blocks.blockOf(c->block)) + ")";
    m_artifacts = std::move(artifacts);
    return finish(PlanStatus::LocalMinimum, why);
  }

  // A point of lowest potential inside every block between the start's and the goal's.
  auto optimizer = makeOptimizer(settings.optimizer);
  Random rng(settings.seed);
  const OptimizerSettings optimizerSettings{settings.population, settings.iterations, 0};
  const Objective objective = [&field](Point2 p) { return field.sample(p); };
  int evaluations = 0;
  int regionFallbacks = 0;
  // The candidates in node k: with Free connectivity the pixels of that free part (a legal step
  // joins it to the previous part, so consecutive points are joined locally and a detour between
  // them stays short). Geometric: the pixels reachable from the previous point without leaving its
  // block and block k, or when there are none (a block the geometric graph entered across a wall)
  // every pixel of the start's free component in the block.
  std::vector<std::uint8_t> reached;
  Point2 previous = problem.start;
  for (std::size_t k = 1; k + 1 < descent.size() || (stuck && k < descent.size()); ++k) {
    if (stop.shouldStop())
      return stopped("optimisation");
    const int node = descent[k];
    const auto r = blocks.rect(node);
    SearchRegion region;
    if (blocks.connectivity() == Connectivity::Free) {
      auto inPart = [&](Cell c) {
        return map.isFree(c) && blocks.nodeAtCell(c.col, c.row) == node;
      };
      // With a clearance wanted, only the part's pixels with as much of it as the part offers.
      const double level =
          cost.active() ? partClearance(r, inPart, cache.clearanceField(), wantPx) : 0.0;
      region = SearchRegion(r.x0, r.y0, r.x1, r.y1, [&](Cell c) {
        return inPart(c) && (level <= 0.0 || cache.clearanceField().ofPixel(c) >= level);
      });
    } else {
      const auto p = blocks.rect(blocks.blockAt(previous));
      const CellWindow u{std::min(r.x0, p.x0), std::min(r.y0, p.y0), std::max(r.x1, p.x1),
                         std::max(r.y1, p.y1)};
      reachableInBlocks(map, r, p, u, cellOf(previous), reached);
      const int uw = u.x1 - u.x0;
      region = SearchRegion(r.x0, r.y0, r.x1, r.y1, [&](Cell c) {
        return reached[(c.row - u.y0) * uw + (c.col - u.x0)] != 0;
      });
      if (region.empty()) {
        ++regionFallbacks;
        region = SearchRegion(r.x0, r.y0, r.x1, r.y1,
                              [&](Cell c) { return cache.components.labels()(c) == component; });
      }
    }
    const OptimizerResult best = optimizer->minimise(objective, region, optimizerSettings, rng);
    evaluations += best.evaluations;
    if (best.found) {
      result.keyPoints.push_back(best.best);
      previous = best.best;
    }
  }
  result.diagnostics["region_fallbacks"] = regionFallbacks;
  result.diagnostics["evaluations"] = evaluations;
  timer.lap("optimisation");
  if (stop.shouldStop())
    return stopped("optimisation");

  // Join the points; a blocked segment gets the shortest 8-connected detour, searched in a window
  // around the two blocks that doubles until no path leaving it could be shorter, so the detour
  // does not depend on the window's first size.
  Path waypoints{problem.start};
  waypoints.insert(waypoints.end(), result.keyPoints.begin(), result.keyPoints.end());
  waypoints.push_back(problem.goal);
  if (stuck)
    result.diagnostics["fallback"] = 1;  // the last segment (to the goal) is a detour
  Path& path = result.path;
  std::vector<SegmentKind>& kinds = result.segmentKinds;
  path.push_back(problem.start);
  int detours = 0;
  double detourExpanded = 0;
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    if (stop.shouldStop())
      return stopped("detours");
    const Point2 a = waypoints[i - 1], b = waypoints[i];
    const bool straightFree = segmentFree(map, a, b);
    if (straightFree && cost.comfortable(a, b)) {
      path.push_back(b);
      kinds.push_back(SegmentKind::Straight);
      continue;
    }
    ++detours;
    const auto ra = blocks.rect(blocks.blockAt(a)), rb = blocks.rect(blocks.blockAt(b));
    const Cell ca = cellOf(a), cb = cellOf(b);
    const Point2 sa = centreOf(ca), sb = centreOf(cb);
    auto clip = [&](CellWindow w) {
      return CellWindow{std::max(0, w.x0), std::max(0, w.y0), std::min(map.width(), w.x1),
                        std::min(map.height(), w.y1)};
    };
    auto grown = [](CellWindow w, int m) {
      return CellWindow{w.x0 - m, w.y0 - m, w.x1 + m, w.y1 + m};
    };
    int margin = settings.detourMargin * settings.blockSize;
    CellWindow window = clip(grown({std::min(ra.x0, rb.x0), std::min(ra.y0, rb.y0),
                                    std::max(ra.x1, rb.x1), std::max(ra.y1, rb.y1)},
                                   margin));
    for (;;) {
      const auto search =
          m_dijkstra.shortestPath(map, ca, cb, window, stop, GridDijkstra::Guide::Octile,
                                  cost.active() ? &cost.weights() : nullptr);
      detourExpanded += static_cast<double>(search.expanded);
      if (search.outcome == GridDijkstra::Outcome::Stopped)
        return stopped("detours");
      const bool whole = window == CellWindow::whole(map);
      if (search.outcome == GridDijkstra::Outcome::Found &&
          (whole ||
           search.cost < costBoundOutside(window, map.width(), map.height(), sa, sb) - 1e-9)) {
        Path detour{a};
        for (std::size_t k = 1; k + 1 < search.cells.size(); ++k)
          detour.push_back(centreOf(search.cells[k]));
        detour.push_back(b);
        // Free but short of clearance: straight when no detour has less to pay.
        if (straightFree && cost.segment(a, b) <= cost.path(detour)) {
          path.push_back(b);
          kinds.push_back(SegmentKind::Straight);
          --detours;
          break;
        }
        for (std::size_t k = 1; k < detour.size(); ++k) {
          path.push_back(detour[k]);
          kinds.push_back(SegmentKind::Detour);
        }
        break;
      }
      if (whole)  // cannot happen: start and goal share a free component
        return finish(PlanStatus::NoPath, "no detour found between two points of the path");
      CellWindow next = window;
      if (search.outcome == GridDijkstra::Outcome::Found) {
        // A path of cost c was found, but a shorter one might leave the window: any such path
        // lies in the ellipse |q - a| + |q - b| <= c, so the next window takes in its bounding
        // box (plus 2 px) at once instead of doubling several times.
        const double semiMajor = search.cost / 2, half = distance(sa, sb) / 2;
        const double semiMinor = std::sqrt(std::max(0.0, semiMajor * semiMajor - half * half));
        const Point2 u = half > 0 ? (sb - sa) * (0.5 / half) : Point2{1, 0};
        const double ex = std::hypot(semiMajor * u.x, semiMinor * u.y) + 2;
        const double ey = std::hypot(semiMajor * u.y, semiMinor * u.x) + 2;
        const Point2 m = (sa + sb) * 0.5;
        next = clip({std::min(window.x0, static_cast<int>(std::floor(m.x - ex))),
                     std::min(window.y0, static_cast<int>(std::floor(m.y - ey))),
                     std::max(window.x1, static_cast<int>(std::ceil(m.x + ex)) + 1),
                     std::max(window.y1, static_cast<int>(std::ceil(m.y + ey)) + 1)});
      }
      if (next == window) {  // not found, or the ellipse fits already: double the margin
        margin *= 2;
        next = clip(grown(window, margin));
      }
      window = next;
    }
  }
  result.diagnostics["detours"] = detours;
  result.diagnostics["detour_expanded"] = detourExpanded;
  timer.lap("detours");
  if (stop.shouldStop())
    return stopped("detours");

  if (settings.shortcuts)
    applyShortcuts(map, path, &kinds, stop, cost.active() ? &cost : nullptr);
  if (stop.shouldStop())
    return stopped("shortcuts");
  timer.lap("shortcuts");
  result.diagnostics["waypoints"] = static_cast<double>(path.size());
  if (radiusPx > 0.0 || cost.active())
    reportClearance(cache.clearanceField(), path, radiusPx, wantPx, result.diagnostics);

  m_artifacts = std::move(artifacts);
  return finish(PlanStatus::Success,
                stuck ? "path found; the block descent got stuck and a grid Dijkstra finished it"
                      : "path found");
}

}  // namespace bd
