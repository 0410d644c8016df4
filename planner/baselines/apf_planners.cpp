// SPDX-License-Identifier: MIT
#include "planner/baselines/apf_planners.h"

#include <algorithm>
#include <cmath>
#include <deque>

#include "planner/paths/line_of_sight.h"

namespace bd::baselines {

namespace {

// Central differences of a bilinearly interpolated field, half a pixel either side.
Point2 numericGradient(const Grid2D<double>& field, Point2 p) {
  constexpr double h = 0.5;
  return {
      (sampleBilinear(field, {p.x + h, p.y}) - sampleBilinear(field, {p.x - h, p.y})) / (2 * h),
      (sampleBilinear(field, {p.x, p.y + h}) - sampleBilinear(field, {p.x, p.y - h})) / (2 * h)};
}

Point2 centroid(const std::deque<Point2>& points) {
  Point2 sum;
  for (const Point2& p : points)
    sum = sum + p;
  return sum * (1.0 / static_cast<double>(points.size()));
}

}  // namespace

std::string ApfPlanner::description() const {
  if (m_adaptive)
    return "Adaptive-gain APF: descent whose attractive/repulsive gains change at each trap.\n"
           "Khatib 1986 with a gain-adaptation rule (see apf_planners.h); the paper's ref. [82].";
  return "Standard artificial potential field: gradient descent on the Bulldozer field.\n"
         "Khatib 1986; it stops with LocalMinimum where the field traps it.";
}

ParameterSpecs ApfPlanner::parameters() const {
  const FieldParameters defaults;
  using T = ParameterSpec::Type;
  ParameterSpecs specs = {
      {"step", T::Double, 0.01, 10, "0.5", {}, "length of one descent step in px"},
      {"max-steps", T::Int, 1, 1e7, "20000", {}, "give up (LocalMinimum) after this many steps"},
      {"window",
       T::Int,
       4,
       10000,
       "40",
       {},
       "trap test: steps over which the robot must move a quarter of what it stepped"},
      {"attraction",
       T::Double,
       0,
       1e6,
       std::to_string(defaults.attraction),
       {},
       "a: attraction per px of distance to the goal"},
      {"repulsion",
       T::Double,
       0,
       1e6,
       std::to_string(defaults.repulsion),
       {},
       "b: height of one obstacle cell's Gaussian bump"},
      {"sigma",
       T::Double,
       0.1,
       100,
       std::to_string(defaults.sigmaX),
       {},
       "sx = sy: width of the Gaussian bumps in px"}};
  if (m_adaptive) {
    specs.push_back({"adapt",
                     T::Double,
                     0.1,
                     90,
                     "10",
                     {},
                     "percent by which the gains change at each trap (kr up, ka down)"});
    specs.push_back(
        {"max-adaptations", T::Int, 0, 10000, "40", {}, "traps survived before giving up"});
  }
  specs.push_back(robotRadiusSpec());
  return specs;
}

Result ApfPlanner::solve(const Problem& problem, const StopCondition& stop) {
  Stopwatch clock;
  const ParameterSpecs specs = parameters();
  const ParameterSet& params = problem.parameters;
  if (auto failure = checkProblem(problem, specs, m_inflated))
    return *failure;
  const OccupancyGrid& map = m_inflated.current();

  FieldParameters field;
  field.attraction = getDouble(specs, params, "attraction");
  field.repulsion = getDouble(specs, params, "repulsion");
  field.sigmaX = field.sigmaY = getDouble(specs, params, "sigma");
  if (!m_inflated.lastWasHit() || !m_haveRepulsive || !(field == m_fieldParams)) {
    m_repulsive = repulsiveField(map, field);
    m_fieldParams = field;
    m_haveRepulsive = true;
  }
  Result result;
  result.timings.push_back({"field", clock.lap()});
  // The standard APF descends the unmodified field itself; the adaptive one weighs its two parts.
  const Grid2D<double> potential =
      m_adaptive ? Grid2D<double>() : potentialField(m_repulsive, problem.goal, field);
  result.timings.push_back({"potential", clock.lap()});

  const double step = getDouble(specs, params, "step");
  const int maxSteps = getInt(specs, params, "max-steps");
  const auto window = static_cast<std::size_t>(getInt(specs, params, "window"));
  const double adapt = m_adaptive ? getDouble(specs, params, "adapt") / 100.0 : 0.0;
  const int maxAdaptations = m_adaptive ? getInt(specs, params, "max-adaptations") : 0;
  double ka = 1.0, kr = 1.0;
  int adaptations = 0;
  bool escaping = false;
  double trapDistance = 0.0;

  auto gradient = [&](Point2 p) {
    if (!m_adaptive)
      return numericGradient(potential, p);
    const Point2 toGoal = p - problem.goal;
    const double d = toGoal.norm();
    const Point2 attract = d > 0 ? toGoal * (field.attraction / d) : Point2{};
    return attract * ka + numericGradient(m_repulsive, p) * kr;
  };
  auto trapped = [&](Point2 where, const std::string& why) {
    Result r;
    r.status = PlanStatus::LocalMinimum;
    r.trap = where;
    r.message = name() + " is trapped at " + formatPoint(where) + ": " + why +
                (m_adaptive ? " (after " + std::to_string(adaptations) + " gain adaptations)" : "");
    r.timings = result.timings;
    r.timings.push_back({"descent", clock.lap()});
    r.diagnostics["adaptations"] = adaptations;
    r.totalMs = clock.totalMs();
    return r;
  };

  Path path{problem.start};
  std::deque<Point2> recent{problem.start};
  Point2 p = problem.start;
  int steps = 0;
  for (; steps < maxSteps; ++steps) {
    if ((steps & 255) == 0 && stop.shouldStop()) {
      Result stopped = stoppedResult(stop, name());
      stopped.totalMs = clock.totalMs();
      return stopped;
    }
    if (distance(p, problem.goal) <= step && segmentFree(map, p, problem.goal)) {
      path.push_back(problem.goal);
      result.path = std::move(path);
      result.status = PlanStatus::Success;
      result.message = "path found";
      result.timings.push_back({"descent", clock.lap()});
      result.diagnostics["steps"] = steps;
      result.diagnostics["adaptations"] = adaptations;
      result.totalMs = clock.totalMs();
      return result;
    }

    // Detect a trap; the adaptive planner changes its gains and goes on, the standard one stops.
    std::string why;
    bool oscillating = false;
    const Point2 g = gradient(p);
    const double norm = g.norm();
    Point2 next = p;
    if (norm < 1e-12) {
      why = "the field's gradient vanishes";
    } else {
      double length = step;
      for (int halving = 0; halving < 4; ++halving, length *= 0.5) {
        next = p - g * (length / norm);
        if (segmentFree(map, p, next))
          break;
        next = p;
      }
      if (next == p)
        why = "every step would enter an obstacle";
    }
    if (why.empty() && recent.size() > window &&
        distance(p, recent.front()) < 0.25 * step * static_cast<double>(window)) {
      oscillating = true;
      why = "it oscillates (moved less than a quarter of its steps over " + std::to_string(window) +
            " steps)";
    }
    if (!why.empty()) {
      const Point2 where = oscillating ? centroid(recent) : p;
      if (!m_adaptive || adaptations >= maxAdaptations)
        return trapped(where, why);
      ++adaptations;
      kr *= 1.0 + adapt;
      ka *= 1.0 - adapt;
      escaping = true;
      trapDistance = distance(where, problem.goal);
      recent.assign(1, p);
      continue;
    }

    p = next;
    path.push_back(p);
    recent.push_back(p);
    if (recent.size() > window + 1)
      recent.pop_front();
    if (escaping && distance(p, problem.goal) < trapDistance - 2 * step)
      escaping = false;
    if (!escaping && (kr != 1.0 || ka != 1.0)) {
      kr = std::max(1.0, kr / (1.0 + adapt));
      ka = std::min(1.0, ka / (1.0 - adapt));
    }
  }
  return trapped(centroid(recent), "no goal after " + std::to_string(maxSteps) + " steps");
}

}  // namespace bd::baselines
