// SPDX-License-Identifier: MIT
// The mean distance from a goal to the pixel centres of a rectangle, without visiting the pixels
// when the goal is far: what a block's attraction a * mean(E) costs per goal in O(1) instead of
// O(s^2). The block value stays the mean over the block's pixels as the paper defines it; the
// difference to the direct mean is bounded (the .cpp derives the bound, the test checks it).
#pragma once

#include <vector>

#include "planner/core/geometry.h"

namespace bd {

// The mean of |p - g| over the nx x ny pixel centres p of one rectangle shape, for any goal g.
// Far from the goal: the Taylor expansion of |p - g| around the rectangle's centre c, terms of
// degree 0..9 (the odd ones vanish on the symmetric lattice), with the remainder bounded by
//   K10 rho^10 / (10! (d - rho)^9),  d = |c - g|, rho = the largest |p - c|, K10 = 1e5.
// Near the goal (d below a threshold where that bound reaches relativeTolerance * d): the direct
// mean over the pixels.
class DistanceMean {
 public:
  // Shapes of at least one pixel. relativeTolerance: the largest remainder bound accepted for the
  // expansion, relative to d (the default is 2^-44, about 256 units in the last place of d).
  DistanceMean(int nx, int ny, double relativeTolerance = kDefaultTolerance);

  static constexpr double kDefaultTolerance = 5.684341886080802e-14;  // 2^-44
  static constexpr double kK10 = 1e5;  // >= max over [-1, 1] of |Q_10| (see the .cpp)

  int nx() const { return m_nx; }
  int ny() const { return m_ny; }
  double rho() const { return m_rho; }
  // Below this centre-to-goal distance the mean is taken directly over the pixels.
  double directRadius() const { return m_directRadius; }

  // The mean over the rectangle [x0, x0 + nx) x [y0, y0 + ny) (pixel centres x + 0.5, y + 0.5).
  double mean(int x0, int y0, Point2 goal) const;
  // The expansion alone (valid for d > rho), and its remainder bound (infinity for d <= rho).
  double expansion(double dx, double dy) const;  // (dx, dy) = centre - goal
  double remainderBound(double d) const;
  // The direct mean, for any goal (pixel by pixel, rows top to bottom).
  static double direct(int x0, int y0, int nx, int ny, Point2 goal);

  // Q_n(s) with d^n/dt^n |(t, h)| = |(t, h)|^(1-n) Q_n(t / |(t, h)|): coefficients of s^0..s^n.
  static std::vector<double> derivativePolynomial(int n);

 private:
  int m_nx, m_ny;
  double m_rho = 0.0;
  double m_remainderFactor = 0.0;  // K10 rho^10 / 10!
  double m_directRadius = 0.0;
  // P_n(t), t = (dx / d)^2: the lattice mean of |delta|^n Q_n(delta / |delta| . u) / n!, n = 2..8.
  double m_p2[2] = {}, m_p4[3] = {}, m_p6[4] = {}, m_p8[5] = {};
};

// The mean of |p - goal| over every block of a width x height map cut into blockSize blocks (edge
// blocks partial), row-major, index block - 1. Rounding aside, each entry is within
// DistanceMean::remainderBound of the direct mean (0 for the blocks near the goal).
std::vector<double> meanDistancePerBlock(int width, int height, int blockSize, Point2 goal);

}  // namespace bd
