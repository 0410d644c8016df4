// SPDX-License-Identifier: MIT
// The paper's potential field F = a*E + b*sum_o G_o over the whole map, sampled at pixel centres.
// E is the Euclidean distance to the goal; G_o(x,y) = exp(-((x-xo)^2/(2 sx^2) + (y-yo)^2/(2 sy^2)))
// for every occupied (or unknown) cell o. The paper prints the exponent without its minus sign: a
// typo, its text describes a bump that decays away from the obstacle.
#pragma once

#include <cmath>
#include <memory>
#include <vector>

#include "planner/core/geometry.h"
#include "planner/core/grid2d.h"
#include "planner/core/occupancy_grid.h"

namespace bd {

// Defaults (pixels, field units): a = 1 per pixel of distance, so the attraction of a 100 px map
// spans 0..140; b = 4 and sx = sy = 2 px, so a solid obstacle's interior sits about
// b * 2 pi sx sy = 100 above the attraction (a wall 3 px thick: about 55), a free pixel 3 px from a
// wall gets about 10 and one 5 px away about 1. With s = 10 blocks on the paper's 100 x 100 maps
// this reproduces its block figure: free blocks between about 40 and 100, obstacle blocks far
// higher, high ridges along every obstacle and a bowl at the goal.
struct FieldParameters {
  double attraction = 1.0;  // a, per pixel of distance
  double repulsion = 4.0;   // b, height of one obstacle cell's bump
  double sigmaX = 2.0;      // sx in pixels
  double sigmaY = 2.0;      // sy in pixels
  // The Gaussian kernel is cut at this many sigmas (documented in the .cpp with the error bound).
  double truncationSigmas = 6.0;
  friend bool operator==(const FieldParameters&, const FieldParameters&) = default;
};

// b * sum_o G_o at every pixel centre, as a separable convolution of the occupancy mask.
// Depends only on the map and (b, sx, sy): compute it once per map, reuse it for every goal.
Grid2D<double> repulsiveField(const OccupancyGrid& map, const FieldParameters& params);
// The same into `out`, reusing its storage when it already has the map's size (every value is
// overwritten). For callers that recompute fields of one size often (editors, benchmarks).
void repulsiveField(const OccupancyGrid& map, const FieldParameters& params, Grid2D<double>& out);

// The same sum by brute force over every obstacle cell, for tests (O(cells * obstacles)).
Grid2D<double> repulsiveFieldBruteForce(const OccupancyGrid& map, const FieldParameters& params);

// a * E + repulsive at the pixel centre (c + 0.5, r + 0.5), E measured to `goal`: the one formula
// every full field and every on-demand sample uses, so they agree bit for bit.
inline double potentialAt(const Grid2D<double>& repulsive, Point2 goal,
                          const FieldParameters& params, int c, int r) {
  const double dx = c + 0.5 - goal.x, dy = r + 0.5 - goal.y;
  return params.attraction * std::sqrt(dx * dx + dy * dy) + repulsive(c, r);
}

// a * E + repulsive, with E measured from each pixel centre to `goal` (every pixel: for views and
// tests; the planner samples with samplePotential and values blocks with blockPotentialMeans).
Grid2D<double> potentialField(const Grid2D<double>& repulsive, Point2 goal,
                              const FieldParameters& params);

// sampleBilinear(potentialField(repulsive, goal, params), p), bit for bit, from the four pixels
// around p only: what the optimizer's samples cost per goal.
double samplePotential(const Grid2D<double>& repulsive, Point2 goal, const FieldParameters& params,
                       Point2 p);

// The mean of the potential over every block (row-major, index block - 1) from the repulsive
// field's block means (per map: blockMeans(repulsive, s)) and the mean distance to the goal
// (meanDistancePerBlock: O(1) per block far from the goal, within a bound of the direct mean).
// O(blocks), not O(pixels).
std::vector<double> blockPotentialMeans(const std::vector<double>& repulsiveMeans, int width,
                                        int height, int blockSize, Point2 goal,
                                        const FieldParameters& params);

// One goal's potential, evaluated where it is asked for from the per-map repulsive field (shared,
// not copied): what the planner hands to the views instead of a full per-goal field. full() builds
// every pixel for a view that shows them all.
struct GoalField {
  std::shared_ptr<const Grid2D<double>> repulsive;
  Point2 goal;
  FieldParameters params;

  bool empty() const { return !repulsive || repulsive->empty(); }
  int width() const { return repulsive ? repulsive->width() : 0; }
  int height() const { return repulsive ? repulsive->height() : 0; }
  bool inBounds(Cell c) const { return repulsive && repulsive->inBounds(c); }
  double at(Cell c) const { return potentialAt(*repulsive, goal, params, c.col, c.row); }
  double sample(Point2 p) const { return empty() ? 0.0 : samplePotential(*repulsive, goal, params, p); }
  Grid2D<double> full() const {
    return empty() ? Grid2D<double>() : potentialField(*repulsive, goal, params);
  }
};

// The half-width in pixels at which the 1-D kernel of `sigma` is cut: ceil(truncationSigmas *
// sigma).
int truncationRadius(double sigma, double truncationSigmas);

// Bilinear interpolation of a field sampled at pixel centres, clamped at the borders.
double sampleBilinear(const Grid2D<double>& field, Point2 p);

}  // namespace bd
