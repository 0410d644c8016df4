// SPDX-License-Identifier: MIT
#include "planner/registry/parameter_checks.h"

#include <algorithm>
#include <cmath>

#include "planner/registry/planner_registry.h"

namespace bd {

std::optional<std::string> checkBlockSize(int blockSize, const OccupancyGrid& map) {
  if (blockSize <= std::max(map.width(), map.height()))
    return std::nullopt;
  return "block: " + std::to_string(blockSize) + " px is larger than the " +
         std::to_string(map.width()) + "x" + std::to_string(map.height()) + " map";
}

std::optional<std::string> checkPlannerParameters(const std::string& plannerName,
                                                  const ParameterSet& set,
                                                  const OccupancyGrid& map) {
  const auto planner = makePlanner(plannerName);
  if (!planner)
    return std::nullopt;  // not in the registry: the caller names an unknown planner its own way
  const ParameterSpecs specs = planner->parameters();
  if (auto problem = validate(specs, set))
    return problem;
  if (findSpec(specs, "block") && set.has("block"))
    return checkBlockSize(getInt(specs, set, "block"), map);
  return std::nullopt;
}

}  // namespace bd
