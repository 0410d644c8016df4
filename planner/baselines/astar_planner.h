// SPDX-License-Identifier: MIT
// `astar`: 8-connected A* with the octile heuristic and no corner cutting (a diagonal move needs
// both side cells free), on the map resampled to a "resolution" (see coarse_grid.h); Hart, Nilsson
// and Raphael 1968. At native resolution its lengths are the Moving AI benchmarks' optimal ones.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "planner/baselines/baseline_support.h"
#include "planner/baselines/coarse_grid.h"
#include "planner/core/planner.h"

namespace bd::baselines {

class AStarPlanner : public Planner {
 public:
  std::string name() const override { return "astar"; }
  std::string description() const override;
  ParameterSpecs parameters() const override;
  Result solve(const Problem& problem, const StopCondition& stop) override;

 private:
  struct QueueEntry {
    double f;
    double g;
    std::uint32_t cell;
  };

  void prepareBuffers(std::size_t cells);
  // Runs the search between two free cells; false when the goal is unreachable or it stopped.
  bool search(std::uint32_t startCell, std::uint32_t goalCell, const StopCondition& stop,
              std::size_t& expanded);

  InflatedMapCache m_inflated;
  const OccupancyGrid* m_gridSource = nullptr;  // the inflated map m_grid was made from
  int m_gridResolution = -1;
  CoarseGrid m_grid;

  // Search buffers, reused across queries: an entry is valid only when its stamp is the
  // current generation, so a new query costs nothing to reset.
  std::vector<double> m_g;
  std::vector<std::uint32_t> m_parent;
  std::vector<std::uint32_t> m_seen;
  std::vector<std::uint32_t> m_closed;
  std::uint32_t m_generation = 0;
  std::vector<QueueEntry> m_open;
};

}  // namespace bd::baselines
