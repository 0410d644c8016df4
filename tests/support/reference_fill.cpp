// SPDX-License-Identifier: MIT
#include "tests/support/reference_fill.h"

#include <cmath>
#include <deque>
#include <limits>
#include <set>
#include <utility>
#include <vector>

namespace bd::test {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

double strictlyAbove(double x, double w) {
  const double sum = x + w;
  return sum > x ? sum : std::nextafter(x, kInfinity);
}

struct Graph {
  const BlockGrid& blocks;
  int goal;

  int size() const { return blocks.nodeCount(); }
  bool node(int id) const { return id == goal || blocks.passable(id); }
  const std::vector<int>& next(int id) const { return blocks.neighbours(id); }
};

std::vector<bool> reachableByBfs(const Graph& g) {
  std::vector<bool> seen(g.size() + 1, false);
  std::deque<int> queue{g.goal};
  seen[g.goal] = true;
  while (!queue.empty()) {
    const int c = queue.front();
    queue.pop_front();
    for (int n : g.next(c))
      if (g.node(n) && !seen[n]) {
        seen[n] = true;
        queue.push_back(n);
      }
  }
  return seen;
}

bool noLowerNeighbour(const Graph& g, const std::vector<double>& v, int id) {
  for (int n : g.next(id))
    if (g.node(n) && v[n - 1] < v[id - 1])
      return false;
  return true;
}

FillEvent eventFor(const Graph& g, const std::vector<double>& v, int k, int id, double after) {
  FillEvent e;
  e.k = k;
  e.block = id;
  e.before = v[id - 1];
  e.after = after;
  for (int n : g.next(id))
    e.neighbours.emplace_back(n, v[n - 1]);
  return e;
}

// F by Dijkstra over the reachable nodes (an ordered set as the open list).
std::vector<double> drainSafeBase(const Graph& g, const std::vector<bool>& reach, double gap,
                                  double slope) {
  const BlockGrid& b = g.blocks;
  const double side = std::max(gap, slope * double(b.blockSize()));
  const double corner = std::max(gap, slope * double(b.blockSize()) * std::sqrt(2.0));
  std::vector<double> f = b.values();
  std::vector<double> best(g.size() + 1, kInfinity);
  std::vector<bool> done(g.size() + 1, false);
  std::set<std::pair<double, int>> open;
  best[g.goal] = b.value(g.goal);
  open.insert({best[g.goal], g.goal});
  while (!open.empty()) {
    const auto [fc, c] = *open.begin();
    open.erase(open.begin());
    done[c] = true;
    f[c - 1] = fc;
    for (int n : g.next(c)) {
      if (!g.node(n) || !reach[n] || done[n])
        continue;
      const bool diagonal = b.rowOf(c) != b.rowOf(n) && b.colOf(c) != b.colOf(n);
      const double candidate = std::max(b.value(n), strictlyAbove(fc, diagonal ? corner : side));
      if (candidate < best[n]) {
        open.erase({best[n], n});
        best[n] = candidate;
        open.insert({candidate, n});
      }
    }
  }
  return f;
}

FillResult ramp(const Graph& g, const FillOptions& options) {
  const BlockGrid& b = g.blocks;
  const bool literal = options.strategy == FillStrategy::LiteralRamp;
  FillResult r;
  r.values = b.values();
  const std::vector<bool> reach = reachableByBfs(g);
  double lo = kInfinity, hi = -kInfinity;
  int reachable = 0;
  for (int id = 1; id <= g.size(); ++id) {
    if (g.node(id) && id != g.goal && noLowerNeighbour(g, r.values, id))
      r.initialMinima.push_back(id);
    if (!reach[id]) {
      if (b.passable(id))
        r.unreachable.push_back(id);
      continue;
    }
    ++reachable;
    lo = std::min(lo, b.value(id));
    hi = std::max(hi, b.value(id));
  }
  const double span = hi > lo ? hi - lo : 1.0;
  const double nodes = double(reachable);
  const double gap = std::max(options.epsilon, span / nodes);
  const std::vector<double> base =
      literal ? b.values() : drainSafeBase(g, reach, gap, options.slope);
  double top = hi;
  for (int id = 1; id <= g.size(); ++id)
    if (reach[id])
      top = std::max(top, base[id - 1]);
  const double v1 = options.rampTop != 0.0 ? options.rampTop : top + span;
  r.rampTop = v1;
  const double step = options.literalStep != 0.0 ? options.literalStep : std::abs(v1) / 400.0;

  std::vector<int> raisedAt(g.size() + 1, 0);
  double lift = 0.0, last = 0.0;
  for (int k = 1;; ++k) {
    int lowest = 0;
    for (int id = 1; id <= g.size(); ++id) {
      if (id == g.goal || !reach[id] || !noLowerNeighbour(g, r.values, id))
        continue;
      if (lowest == 0 || r.values[id - 1] < r.values[lowest - 1])
        lowest = id;
    }
    if (lowest == 0)
      break;
    if (raisedAt[lowest] != 0) {
      r.cycle = FillCycle{lowest, k, raisedAt[lowest], r.values[lowest - 1]};
      break;
    }
    double after = 0.0;
    if (literal) {
      last = k == 1 ? v1 : last - 1.5 * step / (double(k) - 0.5);
      after = last;
    } else {
      if (k == 1)
        lift = std::max(0.0, v1 - base[lowest - 1] - gap * 0.5);
      after = base[lowest - 1] + lift + gap * (nodes / (2.0 * (nodes + double(k - 1))));
    }
    r.trace.push_back(eventFor(g, r.values, k, lowest, after));
    r.values[lowest - 1] = after;
    raisedAt[lowest] = k;
  }
  return r;
}

FillResult flood(const Graph& g, const FillOptions& options) {
  FillResult r;
  r.values = g.blocks.values();
  std::vector<double>& v = r.values;
  const std::vector<bool> reach = reachableByBfs(g);
  for (int id = 1; id <= g.size(); ++id) {
    if (g.node(id) && id != g.goal && noLowerNeighbour(g, v, id))
      r.initialMinima.push_back(id);
    if (!reach[id] && g.blocks.passable(id))
      r.unreachable.push_back(id);
  }
  std::vector<bool> visited(g.size() + 1, false);
  std::vector<int> open{g.goal};
  visited[g.goal] = true;
  while (!open.empty()) {
    std::size_t at = 0;
    for (std::size_t i = 1; i < open.size(); ++i) {
      const int a = open[i], b = open[at];
      if (v[a - 1] < v[b - 1] || (v[a - 1] == v[b - 1] && a < b))
        at = i;
    }
    const int c = open[at];
    open.erase(open.begin() + std::ptrdiff_t(at));
    for (int n : g.next(c)) {
      if (visited[n] || !g.node(n))
        continue;
      visited[n] = true;
      if (!(v[n - 1] > v[c - 1])) {
        const double after = strictlyAbove(v[c - 1], options.epsilon);
        r.trace.push_back(eventFor(g, v, int(r.trace.size()) + 1, n, after));
        v[n - 1] = after;
      }
      open.push_back(n);
    }
  }
  return r;
}

}  // namespace

FillResult referenceFill(const BlockGrid& blocks, int goalBlock, const FillOptions& options) {
  const Graph g{blocks, goalBlock};
  return options.strategy == FillStrategy::PriorityFlood ? flood(g, options) : ramp(g, options);
}

}  // namespace bd::test
