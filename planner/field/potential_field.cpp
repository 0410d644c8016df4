// SPDX-License-Identifier: MIT
// The repulsive sum b * sum_o G_o is a convolution of the obstacle mask (1 on occupied and unknown
// cells, 0 on free ones) with the kernel b * gx(dx) * gy(dy), gx(d) = exp(-d^2 / (2 sx^2)); the
// kernel is separable, so two 1-D passes (cv::sepFilter2D) compute it in O(cells * (Rx + Ry)).
// Outside the map counts as "no obstacle" (BORDER_CONSTANT 0): the map's frame is not a wall.
//
// Truncation: the 1-D kernels are cut at R = ceil(truncationSigmas * sigma) pixels. Every omitted
// source has |dx| > Rx or |dy| > Ry, so the absolute error at any pixel is at most
//   b * (Tx * Sy + Sx * Ty),   S = sum_d g(d) <= 1 + sqrt(2 pi) sigma,
//   T = sum_{|d| > R} g(d) <= 2 exp(-R^2 / (2 sigma^2)) / (1 - exp(-R / sigma^2)).
// With the default 6 sigmas, exp(-18) = 1.5e-8: the error is below 1e-7 * b * (1 + sigma) per
// pixel, far below one obstacle cell's own bump b. Where no source lies farther than R, the result
// equals the brute-force sum to rounding (the test checks 1e-6 relative).
#include "planner/field/potential_field.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "planner/core/input_error.h"
#include "planner/field/distance_means.h"

namespace bd {
namespace {

void checkParameters(const FieldParameters& p) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(p.sigmaX))
    throw InputError("field: sigmaX must be > 0, got " + std::to_string(p.sigmaX));
  if (!positive(p.sigmaY))
    throw InputError("field: sigmaY must be > 0, got " + std::to_string(p.sigmaY));
  if (!positive(p.truncationSigmas))
    throw InputError("field: truncationSigmas must be > 0, got " +
                     std::to_string(p.truncationSigmas));
  if (!std::isfinite(p.repulsion) || p.repulsion < 0.0)
    throw InputError("field: repulsion (b) must be >= 0, got " + std::to_string(p.repulsion));
  if (!std::isfinite(p.attraction) || p.attraction < 0.0)
    throw InputError("field: attraction (a) must be >= 0, got " + std::to_string(p.attraction));
}

cv::Mat gaussianKernel(double sigma, int radius) {
  cv::Mat k(2 * radius + 1, 1, CV_64F);
  for (int d = -radius; d <= radius; ++d)
    k.at<double>(d + radius) = std::exp(-(double(d) * d) / (2.0 * sigma * sigma));
  return k;
}

}  // namespace

int truncationRadius(double sigma, double truncationSigmas) {
  return std::max(1, static_cast<int>(std::ceil(truncationSigmas * sigma)));
}

Grid2D<double> repulsiveField(const OccupancyGrid& map, const FieldParameters& params) {
  Grid2D<double> out;
  repulsiveField(map, params, out);
  return out;
}

void repulsiveField(const OccupancyGrid& map, const FieldParameters& params, Grid2D<double>& out) {
  checkParameters(params);
  const int w = map.width(), h = map.height();
  if (out.width() != w || out.height() != h)
    out = Grid2D<double>(w, h, 0.0);
  if (w == 0 || h == 0)
    return;
  // An 8-bit mask (1 MB per megapixel, not 8): the row pass already produces doubles.
  cv::Mat mask(h, w, CV_8U);
  for (int r = 0; r < h; ++r) {
    auto* row = mask.ptr<std::uint8_t>(r);
    for (int c = 0; c < w; ++c)
      row[c] = map.state(c, r) == CellState::Free ? 0 : 1;
  }
  // A kernel longer than the map only adds zeros: clamp it (keeps tiny maps cheap).
  const int rx = std::min(truncationRadius(params.sigmaX, params.truncationSigmas), w);
  const int ry = std::min(truncationRadius(params.sigmaY, params.truncationSigmas), h);
  cv::Mat kx = gaussianKernel(params.sigmaX, rx) * params.repulsion;
  cv::Mat ky = gaussianKernel(params.sigmaY, ry);
  cv::Mat dst(h, w, CV_64F, out.data().data());  // writes straight into the grid
  cv::sepFilter2D(mask, dst, CV_64F, kx, ky, cv::Point(-1, -1), 0.0, cv::BORDER_CONSTANT);
}

Grid2D<double> repulsiveFieldBruteForce(const OccupancyGrid& map, const FieldParameters& params) {
  checkParameters(params);
  const int w = map.width(), h = map.height();
  Grid2D<double> out(w, h, 0.0);
  std::vector<Cell> sources;
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c)
      if (map.state(c, r) != CellState::Free)
        sources.push_back({c, r});
  const double kx = 1.0 / (2.0 * params.sigmaX * params.sigmaX);
  const double ky = 1.0 / (2.0 * params.sigmaY * params.sigmaY);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      double sum = 0.0;
      for (const Cell& o : sources) {
        const double dx = c - o.col, dy = r - o.row;
        sum += std::exp(-(dx * dx * kx + dy * dy * ky));
      }
      out(c, r) = params.repulsion * sum;
    }
  return out;
}

Grid2D<double> potentialField(const Grid2D<double>& repulsive, Point2 goal,
                              const FieldParameters& params) {
  Grid2D<double> out(repulsive.width(), repulsive.height());
  for (int r = 0; r < repulsive.height(); ++r)
    for (int c = 0; c < repulsive.width(); ++c)
      out(c, r) = potentialAt(repulsive, goal, params, c, r);
  return out;
}

namespace {

// Bilinear interpolation between pixel centres, clamped at the borders; value(x, y) gives a pixel.
template <typename Value>
double bilinear(int width, int height, Point2 p, Value value) {
  // Samples sit at pixel centres (c + 0.5, r + 0.5).
  const double fx = std::clamp(p.x - 0.5, 0.0, double(width - 1));
  const double fy = std::clamp(p.y - 0.5, 0.0, double(height - 1));
  const int x0 = std::min(static_cast<int>(fx), width - 1);
  const int y0 = std::min(static_cast<int>(fy), height - 1);
  const int x1 = std::min(x0 + 1, width - 1);
  const int y1 = std::min(y0 + 1, height - 1);
  const double tx = fx - x0, ty = fy - y0;
  const double top = value(x0, y0) * (1.0 - tx) + value(x1, y0) * tx;
  const double bottom = value(x0, y1) * (1.0 - tx) + value(x1, y1) * tx;
  return top * (1.0 - ty) + bottom * ty;
}

}  // namespace

double sampleBilinear(const Grid2D<double>& field, Point2 p) {
  if (field.empty())
    return 0.0;
  return bilinear(field.width(), field.height(), p, [&](int x, int y) { return field(x, y); });
}

double samplePotential(const Grid2D<double>& repulsive, Point2 goal, const FieldParameters& params,
                       Point2 p) {
  if (repulsive.empty())
    return 0.0;
  return bilinear(repulsive.width(), repulsive.height(), p,
                  [&](int x, int y) { return potentialAt(repulsive, goal, params, x, y); });
}

std::vector<double> blockPotentialMeans(const std::vector<double>& repulsiveMeans, int width,
                                        int height, int blockSize, Point2 goal,
                                        const FieldParameters& params) {
  std::vector<double> out = meanDistancePerBlock(width, height, blockSize, goal);
  if (out.size() != repulsiveMeans.size())
    throw InputError("field: " + std::to_string(repulsiveMeans.size()) +
                     " repulsive block means for " + std::to_string(out.size()) + " blocks");
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = repulsiveMeans[i] + params.attraction * out[i];
  return out;
}

}  // namespace bd
