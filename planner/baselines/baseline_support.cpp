// SPDX-License-Identifier: MIT
#include "planner/baselines/baseline_support.h"

#include <cmath>
#include <cstdio>

#include "planner/core/robot_footprint.h"

namespace bd::baselines {

ParameterSpec robotRadiusSpec() {
  return {"robot-radius",
          ParameterSpec::Type::Double,
          0.0,
          10.0,
          "0",
          {},
          "robot radius in metres: obstacles are grown by it before planning"};
}

const OccupancyGrid& InflatedMapCache::get(const std::shared_ptr<const OccupancyGrid>& map,
                                           double radiusMetres) {
  m_hit = map == m_source && radiusMetres == m_radius;
  if (!m_hit) {
    m_inflated = inflateForPlanning(*map, radiusMetres);
    m_source = map;
    m_radius = radiusMetres;
  }
  return m_inflated;
}

std::string formatPoint(Point2 p) {
  char text[64];
  std::snprintf(text, sizeof text, "(%.2f, %.2f)", p.x, p.y);
  return text;
}

namespace {

Result failed(const CheckFailure& failure) {
  Result r;
  r.status = failure.status;
  r.message = failure.message;
  return r;
}

}  // namespace

std::optional<Result> endpointFailure(const OccupancyGrid& map, Point2 start, Point2 goal,
                                      const OccupancyGrid* original) {
  if (auto failure = bd::checkEndpoints(map, start, goal, original))
    return failed(*failure);
  return std::nullopt;
}

std::optional<Result> connectionFailure(const Components& components, Point2 start, Point2 goal) {
  if (auto failure = bd::checkConnected(components, start, goal))
    return failed(*failure);
  return std::nullopt;
}

std::optional<Result> checkProblem(const Problem& problem, const ParameterSpecs& specs,
                                   InflatedMapCache& inflated,
                                   std::unique_ptr<Components>* components) {
  if (auto text = validate(specs, problem.parameters)) {
    Result r;
    r.status = PlanStatus::InvalidParameters;
    r.message = *text;
    return r;
  }
  const OccupancyGrid& map =
      inflated.get(problem.map, robotFootprint(problem.parameters).radius);
  if (auto invalid = endpointFailure(map, problem.start, problem.goal, problem.map.get()))
    return invalid;
  if (components) {
    if (!inflated.lastWasHit() || !*components)
      *components = std::make_unique<Components>(map);
    if (auto apart = connectionFailure(**components, problem.start, problem.goal))
      return apart;
  }
  return std::nullopt;
}

Result stoppedResult(const StopCondition& stop, const std::string& what) {
  Result r;
  const bool cancelled = stop.reason() == StopCondition::Reason::Cancelled;
  r.status = cancelled ? PlanStatus::Cancelled : PlanStatus::Timeout;
  r.message = what + (cancelled ? " was cancelled" : " ran out of time");
  return r;
}

}  // namespace bd::baselines
