// SPDX-License-Identifier: MIT
// Small fill scenes the field-view tests make themselves: a 100 x 100 map with s = 10, a U-shaped
// wall open towards the top and the goal below it, and a seeded trace of raised blocks; and a block
// view set up on a scene.
#pragma once

#include <QColor>
#include <QImage>
#include <QRectF>
#include <QSize>
#include <cstdlib>
#include <random>
#include <vector>

#include "tests/support/construction_fixture.h"
#include "widgets/fieldview/block_view.h"
#include "widgets/fieldview/fill_scene.h"

namespace bd::testing {

// The values a trace leads to, replayed here without the code under test: event i sets its
// block to `after`.
inline std::vector<double> replay(std::vector<double> values, const std::vector<FillEvent>& trace,
                                  int steps) {
  for (int i = 0; i < steps; ++i)
    values[trace[i].block - 1] = trace[i].after;
  return values;
}

// A seeded trace over `values`: `steps` events raising random passable blocks (some twice), each
// with the true before value and its neighbours' values at that moment.
inline std::vector<FillEvent> randomTrace(const BlockLayout& layout, std::vector<double> values,
                                          int steps, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pick(1, layout.count());
  std::vector<FillEvent> trace;
  double top = 1000.0;
  for (int k = 1; k <= steps; ++k) {
    FillEvent e;
    e.k = k;
    e.block = pick(rng);
    e.before = values[e.block - 1];
    e.after = top;
    top -= 2.5;
    for (int n : layout.neighboursOf(e.block))
      e.neighbours.emplace_back(n, values[n - 1]);
    values[e.block - 1] = e.after;
    trace.push_back(e);
  }
  return trace;
}

// 100 x 100 px, s = 10: a U of walls (cols 30..69, rows 30..69, open at the top), the goal at
// (45.5, 85.5) in block 85, a bowl-shaped field with high values on the walls.
inline FillScene uScene() {
  FillScene scene;
  const int n = 100;
  scene.obstacles = Grid2D<std::uint8_t>(n, n, 0);
  for (int i = 30; i < 70; ++i) {
    for (int t = 0; t < 3; ++t) {
      scene.obstacles(30 + t, i) = 1;  // left arm
      scene.obstacles(67 + t, i) = 1;  // right arm
      scene.obstacles(i, 67 + t) = 1;  // bottom
    }
  }
  scene.goal = {45.5, 85.5};
  scene.start = {50.5, 45.5};
  Grid2D<double> field(n, n, 0.0);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const double d = distance(centreOf({c, r}), scene.goal);
      field(c, r) = d + (scene.obstacles(c, r) ? 5000.0 : 0.0);
    }
  }
  scene.field = field;
  scene.blocks = makeBlockLayout(n, n, 10, 85);
  scene.blocks.passable.assign(scene.blocks.count(), 1);
  scene.blockValues.assign(scene.blocks.count(), 0.0);
  for (int id = 1; id <= scene.blocks.count(); ++id) {
    const BlockGrid::Rect r = scene.blocks.rect(id);
    double sum = 0.0;
    for (int y = r.y0; y < r.y1; ++y) {
      for (int x = r.x0; x < r.x1; ++x)
        sum += scene.field.at(x, y);
    }
    scene.blockValues[id - 1] = sum / ((r.x1 - r.x0) * (r.y1 - r.y0));
  }
  scene.blocks.passable[0] = 0;  // one impassable block, to see it greyed
  scene.fill.trace = randomTrace(scene.blocks, scene.blockValues, 12, 7u);
  scene.fill.values =
      replay(scene.blockValues, scene.fill.trace, static_cast<int>(scene.fill.trace.size()));
  return scene;
}

// uScene with a hand-made construction record (tests/support/construction_fixture.h) after the
// fill: the stepper's construction steps.
inline FillScene uSceneWithConstruction() {
  FillScene scene = uScene();
  scene.construction = handRecord();
  return scene;
}

// Pixels within `tolerance` (sum of channel differences) of `colour` inside `area`.
inline int pixelsNear(const QImage& image, QRectF area, QColor colour, int tolerance = 30) {
  const QRect r = area.toAlignedRect().intersected(image.rect());
  int n = 0;
  for (int y = r.top(); y <= r.bottom(); ++y)
    for (int x = r.left(); x <= r.right(); ++x) {
      const QColor c = image.pixelColor(x, y);
      n += std::abs(c.red() - colour.red()) + std::abs(c.green() - colour.green()) +
               std::abs(c.blue() - colour.blue()) <
           tolerance;
    }
  return n;
}

// The block-view tests' start: `view` at `size`, showing `scene`'s blocks with `values`.
inline void setUpBlockView(BlockView& view, const FillScene& scene, QSize size,
                           const std::vector<double>& values) {
  view.resize(size);
  view.setBlockLayout(scene.blocks);
  view.setValues(values);
}

}  // namespace bd::testing
