// SPDX-License-Identifier: MIT
#include "widgets/fieldview/field_scale.h"

#include <algorithm>
#include <cmath>

namespace bd {

namespace {

std::vector<double> sampleValues(const Grid2D<double>& field,
                                 const Grid2D<std::uint8_t>& obstacles) {
  std::vector<double> values;
  const bool masked = obstacles.width() == field.width() && obstacles.height() == field.height();
  values.reserve(field.data().size());
  for (std::size_t i = 0; i < field.data().size(); ++i) {
    const double v = field.data()[i];
    if (!std::isfinite(v))
      continue;
    if (masked && obstacles.data()[i] != 0)
      continue;
    values.push_back(v);
  }
  if (values.empty() && masked)
    return sampleValues(field, {});
  return values;
}

}  // namespace

ValueRange colourRange(const Grid2D<double>& field, const Grid2D<std::uint8_t>& obstacles,
                       FieldScale scale) {
  std::vector<double> values = sampleValues(field, obstacles);
  if (values.empty())
    return {};
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  ValueRange range{*lo, *hi};
  if (scale == FieldScale::Clipped) {
    // The 95th percentile: the ridges take the top 5 % and saturate, the bowl keeps its contrast.
    const std::size_t at = static_cast<std::size_t>(0.95 * static_cast<double>(values.size() - 1));
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(at),
                     values.end());
    range.upper = values[at];
  } else if (scale == FieldScale::Logarithmic) {
    // The field is non-negative and nearly zero only in the few pixels at the goal: starting the
    // scale at the 1st percentile gives the colours to what is there (a true zero would send log
    // to -inf; the lower end is kept at 1e-3 of the upper end at least).
    const std::size_t at = static_cast<std::size_t>(0.01 * static_cast<double>(values.size() - 1));
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(at),
                     values.end());
    range.upper = std::max(range.upper, 1e-9);
    range.lower = std::max(values[at], range.upper * 1e-3);
  }
  if (!(range.upper > range.lower))
    range.upper = range.lower + (range.lower > 0 ? range.lower : 1.0);
  return range;
}

Grid2D<double> blockValueField(const BlockLayout& layout, const std::vector<double>& values) {
  Grid2D<double> out(layout.widthPx, layout.heightPx, 0.0);
  if (layout.blockSize <= 0 || values.size() < static_cast<std::size_t>(layout.nodeCount()))
    return out;
  for (int r = 0; r < layout.heightPx; ++r)
    for (int c = 0; c < layout.widthPx; ++c)
      out(c, r) = values[layout.nodeAtCell(c, r) - 1];  // a cut block's part shows its own value
  return out;
}

SampleGrid sampleGridFor(int width, int height, int samplesPerSide) {
  SampleGrid grid;
  grid.width = std::max(0, width);
  grid.height = std::max(0, height);
  const int longer = std::max(grid.width, grid.height);
  const int most = std::max(1, samplesPerSide);
  grid.stride = std::max(1, (longer + most - 1) / most);
  grid.cols = (grid.width + grid.stride - 1) / grid.stride;
  grid.rows = (grid.height + grid.stride - 1) / grid.stride;
  return grid;
}

Grid2D<double> sampleField(const SceneField& field, const SampleGrid& grid) {
  if (grid.empty() || field.width() != grid.width || field.height() != grid.height)
    return {};
  Grid2D<double> out(grid.cols, grid.rows, 0.0);
  for (int j = 0; j < grid.rows; ++j) {
    const int y = grid.pixelY(j);
    for (int i = 0; i < grid.cols; ++i)
      out(i, j) = field.at(grid.pixelX(i), y);
  }
  return out;
}

Grid2D<double> sampleBlockValues(const BlockLayout& layout, const std::vector<double>& values,
                                 const SampleGrid& grid) {
  if (grid.empty() || layout.blockSize <= 0 ||
      values.size() < static_cast<std::size_t>(layout.nodeCount()) ||
      layout.widthPx != grid.width || layout.heightPx != grid.height)
    return {};
  Grid2D<double> out(grid.cols, grid.rows, 0.0);
  for (int j = 0; j < grid.rows; ++j) {
    const int y = grid.pixelY(j);
    for (int i = 0; i < grid.cols; ++i)
      out(i, j) = values[layout.nodeAtCell(grid.pixelX(i), y) - 1];  // a cut block's part: its own
  }
  return out;
}

Grid2D<std::uint8_t> sampleMask(const Grid2D<std::uint8_t>& mask, const SampleGrid& grid) {
  if (grid.empty() || mask.width() != grid.width || mask.height() != grid.height)
    return {};
  Grid2D<std::uint8_t> out(grid.cols, grid.rows, 0);
  for (int j = 0; j < grid.rows; ++j) {
    const int y = grid.pixelY(j);
    for (int i = 0; i < grid.cols; ++i)
      out(i, j) = mask(grid.pixelX(i), y);
  }
  return out;
}

}  // namespace bd
