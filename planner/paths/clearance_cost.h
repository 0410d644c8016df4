// SPDX-License-Identifier: MIT
// The clearance the planner asks for beyond the robot's radius, as a cost: a path costs its length
// plus `weight` x (the clearance it lacks, px) per px of length. Detours minimise it and shortcuts
// never raise it, so the path keeps the wanted clearance wherever the map has room and as much as
// there is where it has not (the penalty is least along the middle of a narrow passage). With no
// clearance wanted the cost is the length and nothing changes.
#pragma once

#include "planner/core/geometry.h"
#include "planner/core/grid2d.h"
#include "planner/paths/clearance.h"

namespace bd {

class ClearanceCost {
 public:
  // Per px of lacking clearance per px of length: large, so that clearance comes first (one
  // pixel of clearance for a whole pixel of length is worth a detour of 100 px), finite, so that
  // a path still exists where the map has no room.
  static constexpr double kWeight = 100.0;

  ClearanceCost() = default;
  // `field` on the map as it is; `wantPx` the robot's radius plus the clearance, in px.
  ClearanceCost(const ClearanceField& field, double wantPx);

  bool active() const { return m_field != nullptr && m_wantPx > 0.0; }
  double wantPx() const { return m_wantPx; }
  double lack(Cell c) const;  // px of clearance the pixel lacks, >= 0

  // True when every pixel the segment touches has the wanted clearance.
  bool comfortable(Point2 a, Point2 b) const;
  // Length times (1 + weight x mean lack), the lack sampled every 0.25 px.
  double segment(Point2 a, Point2 b) const;
  double path(const Path& path) const;

  // 1 + weight x lack per pixel: the step weights of GridDijkstra.
  const Grid2D<float>& weights() const { return m_weights; }

 private:
  const ClearanceField* m_field = nullptr;
  double m_wantPx = 0.0;
  Grid2D<float> m_weights;
};

}  // namespace bd
