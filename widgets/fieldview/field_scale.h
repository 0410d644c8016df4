// SPDX-License-Identifier: MIT
// How field values map to colours (and 3-D heights) so that the obstacle ridges, which are orders
// of magnitude above the free space, do not wash out the bowl around the goal.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "planner/core/grid2d.h"
#include "widgets/fieldview/fill_scene.h"

namespace bd {

enum class FieldScale {
  Linear,       // the full range of the free pixels
  Clipped,      // linear up to the 95th percentile of the free pixels; higher saturates
  Logarithmic,  // log10 of the value over the full free range
};

// Which field a view shows: the pixel field before the fill, or the block values at a trace step.
enum class FieldStage { BeforeFill, AfterFill };

struct ValueRange {
  double lower = 0.0;
  double upper = 1.0;
};

// The colour range of `field` under `scale`, measured on the pixels where obstacles is 0 (all
// pixels when obstacles is empty or entirely blocked). Always lower < upper; in Logarithmic
// mode lower > 0.
ValueRange colourRange(const Grid2D<double>& field, const Grid2D<std::uint8_t>& obstacles,
                       FieldScale scale);

// Each pixel holds its block's value: the field the planner sees after the fill.
Grid2D<double> blockValueField(const BlockLayout& layout, const std::vector<double>& values);

// How a view samples a width x height map: one sample every `stride` pixels in both directions,
// sample (i, j) standing for the pixels [i*stride, (i+1)*stride) x [j*stride, (j+1)*stride) and
// taking the value at their middle pixel (the last ones clipped to the map).
struct SampleGrid {
  int width = 0;  // the map, in pixels
  int height = 0;
  int stride = 1;
  int cols = 0;  // the samples
  int rows = 0;
  int pixelX(int i) const { return std::min(i * stride + stride / 2, width - 1); }
  int pixelY(int j) const { return std::min(j * stride + stride / 2, height - 1); }
  bool empty() const { return cols == 0 || rows == 0; }
};
// The finest stride that gives at most `samplesPerSide` samples along the map's longer side
// (stride 1, every pixel, when the map is no larger).
SampleGrid sampleGridFor(int width, int height, int samplesPerSide);
// The field, the block values (each pixel its node's value) and the obstacle mask at the samples.
Grid2D<double> sampleField(const SceneField& field, const SampleGrid& grid);
Grid2D<double> sampleBlockValues(const BlockLayout& layout, const std::vector<double>& values,
                                 const SampleGrid& grid);
Grid2D<std::uint8_t> sampleMask(const Grid2D<std::uint8_t>& mask, const SampleGrid& grid);

}  // namespace bd
