// SPDX-License-Identifier: MIT
#include "planner/registry/planner_registry.h"

#include <utility>

#include "planner/baselines/apf_planners.h"
#include "planner/baselines/astar_planner.h"
#include "planner/baselines/fluid_planner.h"
#include "planner/baselines/ompl_planners.h"
#include "planner/bulldozer/bulldozer_planner.h"

namespace bd {

namespace {

using Factory = std::function<std::unique_ptr<Planner>()>;

// One line per planner. Keep "bulldozer" first: it is the product's default.
const std::vector<std::pair<std::string, Factory>>& registry() {
  static const std::vector<std::pair<std::string, Factory>> entries = {
      {"bulldozer", [] { return std::make_unique<BulldozerPlanner>(); }},
      {"astar", [] { return std::make_unique<baselines::AStarPlanner>(); }},
      {"fluid", [] { return std::make_unique<baselines::FluidPlanner>(); }},
      {"apf", [] { return std::make_unique<baselines::ApfPlanner>(false); }},
      {"adaptive-apf", [] { return std::make_unique<baselines::ApfPlanner>(true); }},
      {"prm",
       [] { return std::make_unique<baselines::OmplPlanner>(baselines::OmplPlanner::Kind::Prm); }},
      {"rrt",
       [] { return std::make_unique<baselines::OmplPlanner>(baselines::OmplPlanner::Kind::Rrt); }},
      {"rrt-star",
       [] {
         return std::make_unique<baselines::OmplPlanner>(baselines::OmplPlanner::Kind::RrtStar);
       }},
      {"rrt-connect",
       [] {
         return std::make_unique<baselines::OmplPlanner>(baselines::OmplPlanner::Kind::RrtConnect);
       }},
  };
  return entries;
}

}  // namespace

std::vector<std::string> plannerNames() {
  std::vector<std::string> names;
  for (const auto& [name, factory] : registry())
    names.push_back(name);
  return names;
}

std::unique_ptr<Planner> makePlanner(const std::string& name) {
  for (const auto& [n, factory] : registry())
    if (n == name)
      return factory();
  return nullptr;
}

}  // namespace bd
