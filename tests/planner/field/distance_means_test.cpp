// SPDX-License-Identifier: MIT
// The mean distance by expansion against the direct mean over the pixels, with the remainder bound
// asserted; the block potential (repulsive block means + a * mean distance) against the block
// means of the full field on the property test's random maps.
#include "planner/field/distance_means.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "planner/blocks/block_grid.h"
#include "planner/field/potential_field.h"
#include "tests/support/random_maps.h"

namespace bd {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// Rounding of a direct mean of n terms of size about `value` and of the expansion: a few n eps.
double roundingAllowance(int n, double value) {
  return 4.0 * (n + 8) * kEps * value;
}

double evalPoly(const std::vector<double>& c, double s) {
  double v = 0.0;
  for (std::size_t i = c.size(); i-- > 0;)
    v = v * s + c[i];
  return v;
}

TEST(DistanceMean, DerivativePolynomialsAreTheDerivativesOfTheDistance) {
  // Q_2 = 1 - s^2, Q_3 = 3 s^3 - 3 s; and d^n/dt^n sqrt(t^2 + h^2) by finite differences.
  EXPECT_EQ(DistanceMean::derivativePolynomial(2), (std::vector<double>{1, 0, -1}));
  EXPECT_EQ(DistanceMean::derivativePolynomial(3), (std::vector<double>{0, -3, 0, 3}));
  const double h = 1.3, step = 1e-2;  // truncation O(step^2), rounding O(eps / step^4)
  auto f = [&](double t) { return std::sqrt(t * t + h * h); };
  for (double t : {-2.0, -0.4, 0.0, 0.7, 3.0}) {
    const double r = f(t), s = t / r;
    const double fourth =
        (f(t - 2 * step) - 4 * f(t - step) + 6 * f(t) - 4 * f(t + step) + f(t + 2 * step)) /
        std::pow(step, 4);
    EXPECT_NEAR(fourth, std::pow(r, -3) * evalPoly(DistanceMean::derivativePolynomial(4), s),
                1e-3 * std::abs(fourth) + 1e-4)
        << "t " << t;
  }
}

TEST(DistanceMean, TheConstantK10BoundsQ10OnMinusOneToOne) {
  // Max of |Q| over a grid of spacing g plus L2 g^2 / 8, L2 = sum k (k - 1) |c_k| >= max |Q''|:
  // between two grid points Q is within L2 g^2 / 8 of the chord, which is within the grid's max.
  const std::vector<double> q = DistanceMean::derivativePolynomial(10);
  double curvature = 0.0;
  for (std::size_t k = 2; k < q.size(); ++k)
    curvature += double(k) * double(k - 1) * std::abs(q[k]);
  const int n = 2000000;
  const double g = 2.0 / n;
  double best = 0.0;
  for (int i = 0; i <= n; ++i)
    best = std::max(best, std::abs(evalPoly(q, -1.0 + i * g)));
  EXPECT_NEAR(best, 99225.0, 1e-6 * 99225.0);  // at s = 0: 315^2
  EXPECT_LE(best + curvature * g * g / 8, DistanceMean::kK10);
}

TEST(DistanceMean, ExpansionIsWithinItsBoundOfTheDirectMean) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(0.0, 2 * M_PI), unit(0.0, 1.0);
  const int shapes[][2] = {{10, 10}, {7, 10}, {10, 3}, {3, 1}, {2, 2}, {25, 25}, {50, 17}};
  int checked = 0, tight = 0;
  for (const auto& shape : shapes) {
    const DistanceMean m(shape[0], shape[1]);
    for (int k = 0; k < 400; ++k) {
      // From just outside rho (where the bound is large but must hold) to far beyond the direct
      // radius (where it is below the tolerance).
      const double d = m.rho() + 0.5 + unit(rng) * unit(rng) * 8 * (m.directRadius() + 10);
      const double a = angle(rng);
      const int x0 = 1000, y0 = 2000;
      const Point2 c{x0 + shape[0] / 2.0, y0 + shape[1] / 2.0};
      const Point2 goal{c.x - d * std::cos(a), c.y - d * std::sin(a)};
      const double direct = DistanceMean::direct(x0, y0, shape[0], shape[1], goal);
      const double expanded = m.expansion(c.x - goal.x, c.y - goal.y);
      const double bound = m.remainderBound(d);
      const double allowed = bound + roundingAllowance(shape[0] * shape[1], d + m.rho());
      EXPECT_LE(std::abs(expanded - direct), allowed)
          << shape[0] << "x" << shape[1] << " d " << d << " bound " << bound;
      const double used = m.mean(x0, y0, goal);  // the expansion or the direct mean
      EXPECT_LE(std::abs(used - direct),
                DistanceMean::kDefaultTolerance * d +
                    roundingAllowance(shape[0] * shape[1], d + m.rho()));
      ++checked;
      tight += d >= m.directRadius();
    }
  }
  EXPECT_GT(tight, checked / 4);  // many samples use the expansion
}

TEST(DistanceMean, PerBlockMeansMatchTheDirectMeansOnEveryBlock) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 12; ++trial) {
    const int w = 20 + static_cast<int>(rng() % 400), h = 20 + static_cast<int>(rng() % 400);
    const int s = 2 + static_cast<int>(rng() % 30);
    const Point2 goal{(rng() % (w * 16)) / 16.0 + 1e-3, (rng() % (h * 16)) / 16.0 + 1e-3};
    const std::vector<double> means = meanDistancePerBlock(w, h, s, goal);
    const int cols = (w + s - 1) / s, rows = (h + s - 1) / s;
    ASSERT_EQ(means.size(), static_cast<std::size_t>(rows * cols));
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) {
        const int nx = std::min(s, w - c * s), ny = std::min(s, h - r * s);
        const double direct = DistanceMean::direct(c * s, r * s, nx, ny, goal);
        const double d = std::hypot(c * s + nx / 2.0 - goal.x, r * s + ny / 2.0 - goal.y);
        EXPECT_LE(std::abs(means[r * cols + c] - direct),
                  DistanceMean::kDefaultTolerance * d + roundingAllowance(nx * ny, d + s))
            << w << "x" << h << " s " << s << " block " << r * cols + c + 1;
      }
  }
}

// The block values the planner uses (per-map repulsive block means + a * mean distance) against
// the block means of the full per-pixel field, on the property test's random maps.
TEST(DistanceMean, BlockPotentialMatchesTheFullFieldsBlockMeansOnRandomMaps) {
  int maps = 0;
  double worst = 0.0;  // |difference| / allowance
  for (int f = 0; f < test::kMapFamilyCount; ++f)
    for (std::uint64_t seed = 0; seed < 30; ++seed) {
      const test::Scenario sc = test::makeScenario(static_cast<test::MapFamily>(f), seed);
      FieldParameters p;
      p.attraction = 0.5 + (seed % 4);
      const int s = 5 + static_cast<int>(seed % 3) * 5;
      const Grid2D<double> rep = repulsiveField(sc.map, p);
      const BlockGrid reference = makeBlocks(potentialField(rep, sc.goal, p), sc.map, s,
                                             Connectivity::Free);
      const std::vector<double> values = blockPotentialMeans(
          blockMeans(rep, s), sc.map.width(), sc.map.height(), s, sc.goal, p);
      ASSERT_EQ(values.size(), static_cast<std::size_t>(reference.count()));
      for (int id = 1; id <= reference.count(); ++id) {
        const BlockGrid::Rect r = reference.rect(id);
        const double d = std::hypot((r.x0 + r.x1) / 2.0 - sc.goal.x, (r.y0 + r.y1) / 2.0 - sc.goal.y);
        const int n = (r.x1 - r.x0) * (r.y1 - r.y0);
        const double allowed = p.attraction * DistanceMean::kDefaultTolerance * (d + s) +
                               roundingAllowance(n, reference.value(id)) * 2;
        const double diff = std::abs(values[id - 1] - reference.value(id));
        ASSERT_LE(diff, allowed) << sc.describe() << " block " << id;
        worst = std::max(worst, diff / allowed);
      }
      ++maps;
    }
  EXPECT_EQ(maps, 210);
  std::printf("[block potential] %d maps, worst |difference| / allowance %.3g\n", maps, worst);
}

TEST(DistanceMean, SamplePotentialIsTheBilinearSampleOfTheFullField) {
  const test::Scenario sc = test::makeScenario(test::MapFamily::Clutter, 3);
  const FieldParameters p;
  const Grid2D<double> rep = repulsiveField(sc.map, p);
  const Grid2D<double> full = potentialField(rep, sc.goal, p);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x(-2.0, sc.map.width() + 2.0), y(-2.0, sc.map.height() + 2.0);
  for (int k = 0; k < 5000; ++k) {
    const Point2 q{x(rng), y(rng)};
    EXPECT_EQ(samplePotential(rep, sc.goal, p, q), sampleBilinear(full, q));  // bit for bit
  }
}

}  // namespace
}  // namespace bd
