// SPDX-License-Identifier: MIT
// A small ConstructionRecord made by hand (for the 100 x 100 U scene of the field-view tests):
// three descent steps, two block searches of three rounds, one detour that needed a second window
// and two shortcut drops, consistent with each other: the detoured path is the joined one with
// the detour in place, the final path the detoured one without the two dropped waypoints.
#pragma once

#include <limits>

#include "planner/bulldozer/construction_record.h"

namespace bd::testing {

inline OptimizerHistory handHistory(const BlockGrid::Rect& r, Point2 best, double bestValue) {
  OptimizerHistory h;
  h.optimizer = "gwo";
  for (int t = 0; t < 3; ++t) {
    OptimizerRound round;
    const double spread = 4.0 / (t + 1);
    for (int i = 0; i < 6; ++i) {
      const double dx = spread * ((i % 3) - 1) * 0.9, dy = spread * ((i / 3) - 0.5) * 0.9;
      round.agents.push_back({best.x + dx + 0.01 * i, best.y + dy});
      round.fitness.push_back(bestValue + spread + i);
    }
    round.leaders = {round.agents[1], round.agents[4], round.agents[0]};
    round.best = t == 2 ? best : round.agents[1];
    round.bestValue = bestValue + (2 - t) * 1.5;
    round.evaluations = 6 * (t + 1);
    (void)r;
    h.rounds.push_back(round);
  }
  return h;
}

inline ConstructionRecord handRecord() {
  ConstructionRecord rec;
  auto neighbour = [](int node, double value) { return DescentNeighbour{node, value, true}; };
  rec.descent.push_back({45, 40.6, 46, {neighbour(35, 50.6), neighbour(46, 38.2), neighbour(55, 39.9)}});
  rec.descent.push_back({46, 38.2, 56, {neighbour(45, 40.6), neighbour(56, 30.1), neighbour(47, 41.0)}});
  rec.descent.push_back({56, 30.1, 85, {neighbour(85, 2.5), neighbour(57, 33.0)}});
  const Point2 start{50.5, 45.5}, goal{45.5, 85.5};
  const Point2 c1{55.2, 44.1}, c2{55.3, 55.7};
  BlockSearch s1;
  s1.node = 46;
  s1.rect = {50, 40, 60, 50};
  s1.found = true;
  s1.chosen = c1;
  s1.value = 36.0;
  s1.history = handHistory(s1.rect, c1, 36.0);
  BlockSearch s2 = s1;
  s2.node = 56;
  s2.rect = {50, 50, 60, 60};
  s2.chosen = c2;
  s2.value = 28.0;
  s2.history = handHistory(s2.rect, c2, 28.0);
  rec.searches = {s1, s2};
  rec.joined = {start, c1, c2, goal};
  const Point2 a{72.5, 60.5}, b{72.5, 75.5}, c{50.5, 80.5};
  DetourRecord d;
  d.segment = 2;
  d.from = c2;
  d.to = goal;
  DetourWindow w0;
  w0.window = {40, 40, 70, 90};
  w0.outcome = GridDijkstra::Outcome::NotFound;
  w0.expanded = {{50, 55}, {51, 55}, {52, 56}};
  w0.expandedCount = 3;
  DetourWindow w1;
  w1.window = {20, 30, 80, 95};
  w1.outcome = GridDijkstra::Outcome::Found;
  w1.cost = 60.0;
  w1.boundOutside = 70.0;
  w1.expanded = {{50, 55}, {51, 55}, {52, 56}, {60, 60}, {70, 70}};
  w1.expandedCount = 5;
  d.windows = {w0, w1};
  d.detour = {c2, a, b, c, goal};
  rec.detours = {d};
  rec.detoured = {start, c1, c2, a, b, c, goal};
  rec.shortcuts = {{1, c1, start, c2}, {1, b, a, c}};
  return rec;
}

}  // namespace bd::testing
