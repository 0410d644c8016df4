// SPDX-License-Identifier: MIT
// One interface for the meta-heuristics that pick the point of lowest potential inside a block
// (the paper's comparison: GWO, PSO, GA, ABC) and an exact search over the block's pixel centres.
// The search space is continuous ([x0, x1) x [y0, y1) in pixel units); a candidate outside the
// region's free pixels is rejected (valued +infinity without calling the objective). Every method
// draws from the caller's seeded Random (random.h) and stops at the shared evaluation budget, so a
// comparison between them is fair and a run can be repeated exactly.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "planner/core/geometry.h"
#include "planner/core/occupancy_grid.h"
#include "planner/optimizers/optimizer_history.h"
#include "planner/optimizers/random.h"

namespace bd {

// The free pixels of a rectangle of the map (typically one block).
class SearchRegion {
 public:
  SearchRegion() = default;
  // Pixels of [x0, x1) x [y0, y1) (clipped to the map) that are free on `map`.
  SearchRegion(const OccupancyGrid& map, int x0, int y0, int x1, int y1);
  // Only the pixels for which `allowed` is true (e.g. those in the start's free component).
  SearchRegion(int x0, int y0, int x1, int y1, const std::function<bool(Cell)>& allowed);

  int x0() const { return m_x0; }
  int y0() const { return m_y0; }
  int x1() const { return m_x1; }
  int y1() const { return m_y1; }
  bool empty() const { return m_free.empty(); }
  const std::vector<Cell>& freeCells() const { return m_free; }
  // True when p lies in one of the region's free pixels.
  bool contains(Point2 p) const;
  // p moved into the rectangle shrunk by kBorderInset on every side. The minimum of a field over a
  // block often lies on the block's border; keeping chosen points a binary fraction of a pixel off
  // the grid lines means segments between them never graze a pixel corner by a rounding error
  // (exact ties stay exact, see line_of_sight.h).
  static constexpr double kBorderInset = 1.0 / 64.0;
  Point2 clamp(Point2 p) const;
  // A uniformly random point of a uniformly random free pixel.
  Point2 randomPoint(Random& rng) const;

 private:
  int m_x0 = 0, m_y0 = 0, m_x1 = 0, m_y1 = 0;
  std::vector<Cell> m_free;
  std::vector<std::uint8_t> m_mask;  // row-major over the rectangle
};

struct OptimizerSettings {
  int population = 20;
  int iterations = 30;
  // Most objective calls allowed (rejected candidates count too); 0 means
  // population * (iterations + 1), the budget of one initialisation plus `iterations` rounds.
  int maxEvaluations = 0;
  int budget() const { return maxEvaluations > 0 ? maxEvaluations : population * (iterations + 1); }
};

struct OptimizerResult {
  Point2 best;
  double value = 0.0;
  int evaluations = 0;  // candidates valued, rejected ones included
  bool found = false;   // false only for an empty region
};

using Objective = std::function<double(Point2)>;

class Optimizer {
 public:
  virtual ~Optimizer() = default;
  virtual std::string name() const = 0;
  // `history` (optional, for teaching) receives every round; without it nothing is recorded.
  // Recording does not change the result.
  virtual OptimizerResult minimise(const Objective& f, const SearchRegion& region,
                                   const OptimizerSettings& settings, Random& rng,
                                   OptimizerHistory* history = nullptr) const = 0;
};

// "gwo", "pso", "ga", "abc", "exact"; nullptr for another name.
std::unique_ptr<Optimizer> makeOptimizer(const std::string& name);
std::vector<std::string> optimizerNames();

}  // namespace bd
