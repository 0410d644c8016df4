// SPDX-License-Identifier: MIT
// Field, blocks and fill times on 100^2, 1000^2 and 4000^2 maps (Google Benchmark).
// The repulsive field is compared with one cv::GaussianBlur pass at the same sigma on the same
// obstacle image (its default kernel size for doubles, and the same kernel size as ours).
// Speed is measured here, never asserted in tests. Results: BENCHMARKS.md.
#include <benchmark/benchmark.h>

#include <map>
#include <opencv2/imgproc.hpp>
#include <random>

#include "planner/blocks/block_grid.h"
#include "planner/field/potential_field.h"
#include "planner/fill/fill.h"

namespace {

using namespace bd;

void box(OccupancyGrid& m, int x0, int y0, int x1, int y1) {
  for (int r = std::max(0, y0); r < std::min(m.height(), y1); ++r)
    for (int c = std::max(0, x0); c < std::min(m.width(), x1); ++c)
      m.setState(c, r, CellState::Occupied);
}

// Clutter and U-traps at the density of the paper's maps, scaled to `size` (seeded).
const OccupancyGrid& benchMap(int size) {
  static std::map<int, OccupancyGrid> cache;
  auto it = cache.find(size);
  if (it != cache.end())
    return it->second;
  OccupancyGrid m(size, size);
  std::mt19937 rng(42);
  const int cells = size / 50;  // one U or a few boxes per 50 x 50 px
  for (int cy = 0; cy < cells; ++cy)
    for (int cx = 0; cx < cells; ++cx) {
      const int x = cx * 50, y = cy * 50;
      if (rng() % 2) {
        const int t = 2 + int(rng() % 3);
        box(m, x + 10, y + 35, x + 40, y + 35 + t);  // a U opening up
        box(m, x + 10, y + 10, x + 10 + t, y + 38);
        box(m, x + 40 - t, y + 10, x + 40, y + 38);
      } else {
        for (int i = 0; i < 3; ++i) {
          const int bx = x + int(rng() % 40), by = y + int(rng() % 40);
          box(m, bx, by, bx + 3 + int(rng() % 8), by + 3 + int(rng() % 8));
        }
      }
    }
  return cache.emplace(size, std::move(m)).first->second;
}

Point2 goalOf(int size) {
  return {size * 0.5 + 0.5, size - 5.5};
}

cv::Mat obstacleImage(const OccupancyGrid& m) {
  cv::Mat img(m.height(), m.width(), CV_64F);
  for (int r = 0; r < m.height(); ++r)
    for (int c = 0; c < m.width(); ++c)
      img.at<double>(r, c) = m.isFree(c, r) ? 0.0 : 1.0;
  return img;
}

void BM_RepulsiveField(benchmark::State& state) {
  const OccupancyGrid& m = benchMap(int(state.range(0)));
  const FieldParameters p;
  for (auto _ : state)
    benchmark::DoNotOptimize(repulsiveField(m, p));
  state.SetItemsProcessed(state.iterations() * m.width() * m.height());
}

// ksize 0: OpenCV derives it from sigma (radius 4 sigma for doubles); otherwise ours (6 sigma).
void BM_GaussianBlurSameSigma(benchmark::State& state) {
  const OccupancyGrid& m = benchMap(int(state.range(0)));
  const FieldParameters p;
  const cv::Mat img = obstacleImage(m);
  const int k = state.range(1) ? 2 * truncationRadius(p.sigmaX, p.truncationSigmas) + 1 : 0;
  cv::Mat out;
  for (auto _ : state) {
    cv::GaussianBlur(img, out, cv::Size(k, k), p.sigmaX, p.sigmaY, cv::BORDER_CONSTANT);
    benchmark::DoNotOptimize(out.data);
  }
  state.SetItemsProcessed(state.iterations() * m.width() * m.height());
}

void BM_PotentialField(benchmark::State& state) {
  const OccupancyGrid& m = benchMap(int(state.range(0)));
  const FieldParameters p;
  const Grid2D<double> rep = repulsiveField(m, p);
  for (auto _ : state)
    benchmark::DoNotOptimize(potentialField(rep, goalOf(m.width()), p));
}

void BM_Blocks(benchmark::State& state) {
  const OccupancyGrid& m = benchMap(int(state.range(0)));
  const FieldParameters p;
  const Grid2D<double> f = potentialField(repulsiveField(m, p), goalOf(m.width()), p);
  const auto conn = state.range(2) ? Connectivity::Free : Connectivity::Geometric;
  for (auto _ : state)
    benchmark::DoNotOptimize(makeBlocks(f, m, int(state.range(1)), conn));
}

// A new goal on a known map: the cached parts and connections valued on the new field.
void BM_BlockValues(benchmark::State& state) {
  const OccupancyGrid& m = benchMap(int(state.range(0)));
  const FieldParameters p;
  const Grid2D<double> f = potentialField(repulsiveField(m, p), goalOf(m.width()), p);
  const BlockGrid cached = makeBlocks(f, m, int(state.range(1)), Connectivity::Free);
  for (auto _ : state)
    benchmark::DoNotOptimize(cached.withValues(f));
  state.counters["nodes"] = double(cached.nodeCount());
}

void BM_Fill(benchmark::State& state) {
  const OccupancyGrid& m = benchMap(int(state.range(0)));
  const FieldParameters p;
  const Grid2D<double> f = potentialField(repulsiveField(m, p), goalOf(m.width()), p);
  const BlockGrid b = makeBlocks(f, m, int(state.range(1)), Connectivity::Free);
  const FillOptions o =
      fillOptionsFor(state.range(2) ? FillStrategy::PriorityFlood : FillStrategy::PaperRamp, p);
  const int goal = b.nodeAt(goalOf(m.width()));
  std::size_t events = 0;
  for (auto _ : state) {
    FillResult r = fillBlocks(b, goal, o);
    events = r.trace.size();
    benchmark::DoNotOptimize(r);
  }
  state.counters["blocks"] = double(b.count());
  state.counters["raised"] = double(events);
}

BENCHMARK(BM_RepulsiveField)
    ->ArgsProduct({{100, 1000, 4000}, {0, 1}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GaussianBlurSameSigma)
    ->ArgsProduct({{100, 1000, 4000}, {0, 1}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PotentialField)->Arg(100)->Arg(1000)->Arg(4000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Blocks)
    ->Args({100, 10, 1})
    ->Args({1000, 10, 1})
    ->Args({1000, 2, 1})
    ->Args({4000, 10, 1})
    ->Args({1000, 2, 0})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BlockValues)
    ->Args({100, 10})
    ->Args({1000, 10})
    ->Args({1000, 2})
    ->Args({4000, 10})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Fill)
    ->Args({100, 10, 0})
    ->Args({1000, 10, 0})
    ->Args({1000, 2, 0})
    ->Args({4000, 10, 0})
    ->Args({4000, 4, 0})
    ->Args({100, 10, 1})
    ->Args({1000, 10, 1})
    ->Args({1000, 2, 1})
    ->Args({4000, 10, 1})
    ->Args({4000, 4, 1})
    ->Unit(benchmark::kMillisecond);

}  // namespace
