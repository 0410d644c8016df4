// SPDX-License-Identifier: MIT
#include "planner/baselines/ompl_planners.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "planner/paths/line_of_sight.h"
#include "planner/paths/shortcuts.h"

namespace bd::baselines {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// Once per process: no console output, and a fixed global seed so that any generator we do not
// seed ourselves is still reproducible (every one we know of is seeded per instance below).
void configureOmplOnce() {
  static const bool done = [] {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(20240613u);
    return true;
  }();
  (void)done;
}

std::uint_fast32_t mixSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ull + stream + 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return static_cast<std::uint_fast32_t>((z ^ (z >> 31)) & 0xFFFFFFFFu);
}

Point2 toPoint(const ob::State* s) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  return {v->values[0], v->values[1]};
}

// A uniform sampler with its own seed that counts what it draws (the "max-samples" budget).
class CountingSampler : public ob::RealVectorStateSampler {
 public:
  CountingSampler(const ob::StateSpace* space, std::uint_fast32_t seed, std::size_t* counter)
      : ob::RealVectorStateSampler(space), m_counter(counter) {
    rng_.setLocalSeed(seed);
  }
  void sampleUniform(ob::State* state) override {
    ++*m_counter;
    ob::RealVectorStateSampler::sampleUniform(state);
  }

 private:
  std::size_t* m_counter;
};

// Exact: every pixel the segment touches must be free (line_of_sight.h).
class GridMotionValidator : public ob::MotionValidator {
 public:
  GridMotionValidator(ob::SpaceInformation* si, const OccupancyGrid& map)
      : ob::MotionValidator(si), m_map(map) {}

  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    const bool ok = segmentFree(m_map, toPoint(a), toPoint(b));
    ++(ok ? valid_ : invalid_);
    return ok;
  }

  bool checkMotion(const ob::State* a, const ob::State* b,
                   std::pair<ob::State*, double>& lastValid) const override {
    const Point2 pa = toPoint(a), pb = toPoint(b);
    if (segmentFree(m_map, pa, pb)) {
      ++valid_;
      return true;
    }
    // The longest free prefix, by bisection on the same exact test (rarely used: only planners
    // that extend towards a state ask for it).
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 30; ++i) {
      const double mid = 0.5 * (lo + hi);
      (segmentFree(m_map, pa, pa + (pb - pa) * mid) ? lo : hi) = mid;
    }
    ++invalid_;
    if (lastValid.first)
      si_->getStateSpace()->interpolate(a, b, lo, lastValid.first);
    lastValid.second = lo;
    return false;
  }

 private:
  const OccupancyGrid& m_map;
};

template <typename Base>
class Seeded : public Base {
 public:
  Seeded(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed) : Base(si) {
    this->rng_.setLocalSeed(seed);
  }
};

// PRM with a deterministic schedule (see the header): milestones, not seconds, drive it.
class CountedPrm : public og::PRM {
 public:
  CountedPrm(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed) : og::PRM(si) {
    rng_.setLocalSeed(seed);
  }

  ob::PathPtr run(const std::function<bool()>& stop, std::size_t roadmapSize,
                  double optimiseSeconds) {
    checkValidity();
    if (!isSetup())
      setup();
    auto until = [this, &stop](std::size_t target) {
      auto calls = std::make_shared<std::size_t>(0);
      const std::size_t maxCalls = 50 * (target + 10);  // expansion may add nothing for a while
      return ob::PlannerTerminationCondition([this, &stop, target, calls, maxCalls] {
        return stop() || milestoneCount() >= target || ++*calls > maxCalls;
      });
    };
    growRoadmap(until(roadmapSize));
    if (stop())
      return nullptr;
    const Vertex s = addMilestone(si_->cloneState(pdef_->getStartState(0)));
    const Vertex g =
        addMilestone(si_->cloneState(pdef_->getGoal()->as<ob::GoalState>()->getState()));
    startM_.push_back(s);
    goalM_.push_back(g);
    const std::size_t batch = std::max<std::size_t>(25, roadmapSize / 4);
    for (int round = 0; !sameComponent(s, g); ++round) {
      if (stop())
        return nullptr;
      const std::size_t target = milestoneCount() + batch;
      if (round % 3 == 2)
        expandRoadmap(until(target));
      else
        growRoadmap(until(target));
    }
    if (optimiseSeconds > 0) {
      const auto end = std::chrono::steady_clock::now() +
                       std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                           std::chrono::duration<double>(optimiseSeconds));
      auto timeUp = [&] { return stop() || std::chrono::steady_clock::now() >= end; };
      for (int round = 0; !timeUp(); ++round) {
        const ob::PlannerTerminationCondition ptc(timeUp);
        if (round % 3 == 2)
          expandRoadmap(ptc);
        else
          growRoadmap(ptc);
      }
    }
    return constructSolution(s, g);
  }
};

ParameterSpec intSpec(const char* name, double lo, double hi, const char* def, const char* what) {
  return {name, ParameterSpec::Type::Int, lo, hi, def, {}, what};
}
ParameterSpec doubleSpec(const char* name, double lo, double hi, const char* def,
                         const char* what) {
  return {name, ParameterSpec::Type::Double, lo, hi, def, {}, what};
}

}  // namespace

std::string OmplPlanner::name() const {
  switch (m_kind) {
    case Kind::Prm:
      return "prm";
    case Kind::Rrt:
      return "rrt";
    case Kind::RrtStar:
      return "rrt-star";
    case Kind::RrtConnect:
      return "rrt-connect";
  }
  return "";
}

std::string OmplPlanner::description() const {
  switch (m_kind) {
    case Kind::Prm:
      return "OMPL's probabilistic roadmap, stopped at its first exact solution.\n"
             "Kavraki, Svestka, Latombe and Overmars 1996.";
    case Kind::Rrt:
      return "OMPL's rapidly-exploring random tree, stopped at its first exact solution.\n"
             "LaValle 1998.";
    case Kind::RrtStar:
      return "OMPL's asymptotically optimal RRT*, returning its best path after N iterations.\n"
             "Karaman and Frazzoli 2011.";
    case Kind::RrtConnect:
      return "OMPL's bidirectional RRT-Connect, stopped at its first exact solution.\n"
             "Kuffner and LaValle 2000.";
  }
  return "";
}

ParameterSpecs OmplPlanner::parameters() const {
  ParameterSpecs specs;
  if (m_kind == Kind::Prm) {
    specs.push_back(intSpec("samples", 1, 1e6, "200",
                            "roadmap milestones built before the query (grows on until solved)"));
    specs.push_back(doubleSpec("optimise-time", 0, 600, "0",
                               "seconds to keep growing the roadmap after the first solution "
                               "(0 = stop at the first; >0 is time-dependent)"));
  }
  if (m_kind == Kind::RrtStar)
    specs.push_back(
        intSpec("samples", 1, 1e7, "2000", "iterations before the best path is returned"));
  if (m_kind != Kind::Prm)
    specs.push_back(doubleSpec("range", 0, 1e6, "0",
                               "longest tree edge in px (0 = OMPL's default, a fifth of the "
                               "map's diagonal)"));
  if (m_kind == Kind::Rrt || m_kind == Kind::RrtStar)
    specs.push_back(
        doubleSpec("goal-bias", 0, 1, "0.05", "probability of sampling the goal itself"));
  specs.push_back(intSpec("max-samples", 10, 1e8, "1000000",
                          "give up (NoPath) after drawing this many random states"));
  specs.push_back(intSpec("seed", 0, 2147483647, "1", "seed of every random generator"));
  specs.push_back({"simplify",
                   ParameterSpec::Type::Bool,
                   0,
                   0,
                   "false",
                   {},
                   "shorten the path by straight-line shortcuts"});
  specs.push_back(robotRadiusSpec());
  return specs;
}

Result OmplPlanner::solve(const Problem& problem, const StopCondition& stop) {
  Stopwatch clock;
  configureOmplOnce();
  const ParameterSpecs specs = parameters();
  const ParameterSet& params = problem.parameters;
  if (auto failure = checkProblem(problem, specs, m_inflated, &m_components))
    return *failure;
  const OccupancyGrid& map = m_inflated.current();
  Result result;
  result.timings.push_back({"checks", clock.lap()});

  const auto seed = static_cast<std::uint64_t>(getInt(specs, params, "seed"));
  const auto maxSamples = static_cast<std::size_t>(getInt(specs, params, "max-samples"));
  std::size_t drawn = 0;
  std::uint64_t samplerIndex = 0;

  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, 0.0);
  bounds.setHigh(0, map.width());
  bounds.setLow(1, 0.0);
  bounds.setHigh(1, map.height());
  space->setBounds(bounds);
  space->setStateSamplerAllocator([&](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<CountingSampler>(s, mixSeed(seed, ++samplerIndex), &drawn);
  });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&map](const ob::State* s) { return map.isFree(toPoint(s)); });
  si->setMotionValidator(std::make_shared<GridMotionValidator>(si.get(), map));
  si->setStateValidityCheckingResolution(1.0 / space->getMaximumExtent());  // about one pixel
  si->setup();

  ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
  start[0] = problem.start.x;
  start[1] = problem.start.y;
  goal[0] = problem.goal.x;
  goal[1] = problem.goal.y;
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal, 1e-9);

  auto outOfBudget = [&] { return stop.shouldStop() || drawn >= maxSamples; };
  const std::uint_fast32_t plannerSeed = mixSeed(seed, 0);
  ob::PathPtr path;
  if (m_kind == Kind::Prm) {
    auto prm = std::make_shared<CountedPrm>(si, plannerSeed);
    prm->setProblemDefinition(pdef);
    path = prm->run(outOfBudget, static_cast<std::size_t>(getInt(specs, params, "samples")),
                    getDouble(specs, params, "optimise-time"));
    result.diagnostics["milestones"] = static_cast<double>(prm->milestoneCount());
  } else {
    ob::PlannerPtr planner;
    std::function<bool()> done = outOfBudget;
    const double range = getDouble(specs, params, "range");
    if (m_kind == Kind::Rrt) {
      auto rrt = std::make_shared<Seeded<og::RRT>>(si, plannerSeed);
      rrt->setRange(range);
      rrt->setGoalBias(getDouble(specs, params, "goal-bias"));
      planner = rrt;
    } else if (m_kind == Kind::RrtConnect) {
      auto rrt = std::make_shared<Seeded<og::RRTConnect>>(si, plannerSeed);
      rrt->setRange(range);
      planner = rrt;
    } else {
      auto rrt = std::make_shared<Seeded<og::RRTstar>>(si, plannerSeed);
      rrt->setRange(range);
      rrt->setGoalBias(getDouble(specs, params, "goal-bias"));
      const auto iterations = static_cast<unsigned>(getInt(specs, params, "samples"));
      og::RRTstar* raw = rrt.get();
      done = [outOfBudget, raw, iterations] {
        return outOfBudget() ||
               (raw->numIterations() >= iterations && std::isfinite(raw->bestCost().value()));
      };
      planner = rrt;
    }
    planner->setProblemDefinition(pdef);
    planner->setup();
    planner->solve(ob::PlannerTerminationCondition(done));
    if (pdef->hasExactSolution())
      path = pdef->getSolutionPath();
  }
  result.timings.push_back({"search", clock.lap()});
  result.diagnostics["samples"] = static_cast<double>(drawn);

  // Stopped is stopped, also when the search had a path by then (RRT* improving one): a stop
  // gives Cancelled or Timeout and no path, as with every other planner.
  if (stop.shouldStop()) {
    Result stopped = stoppedResult(stop, "OMPL's " + name());
    stopped.timings = result.timings;
    stopped.diagnostics = result.diagnostics;
    stopped.totalMs = clock.totalMs();
    return stopped;
  }
  if (!path) {
    result.status = PlanStatus::NoPath;
    result.message = "OMPL's " + name() + " found no path within " + std::to_string(maxSamples) +
                     " samples (max-samples)";
    result.totalMs = clock.totalMs();
    return result;
  }
  const auto& geometric = static_cast<const og::PathGeometric&>(*path);
  for (std::size_t i = 0; i < geometric.getStateCount(); ++i)
    result.path.push_back(toPoint(geometric.getState(i)));
  result.path.front() = problem.start;  // OMPL copies them; make it exact by construction
  result.path.back() = problem.goal;
  if (getBool(specs, params, "simplify")) {
    applyShortcuts(map, result.path, nullptr, stop);  // the bulldozer planner's shortcuts
    result.timings.push_back({"simplify", clock.lap()});
  }
  result.status = PlanStatus::Success;
  result.message = "path found";
  result.totalMs = clock.totalMs();
  return result;
}

}  // namespace bd::baselines
