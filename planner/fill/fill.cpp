// SPDX-License-Identifier: MIT
// Backfilling local-minimum blocks: the paper's ramp (terminating), the literal ramp and
// Priority-Flood. The block graph, what a trap is, each strategy's rule, and where and why the
// product departs from the paper are in FILL.md beside this file.
#include "planner/fill/fill.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <queue>
#include <string>
#include <tuple>

#include "planner/blocks/block_descent.h"
#include "planner/core/input_error.h"

namespace bd {
namespace {

bool isNode(const BlockGrid& b, int id, int goal) {
  return id == goal || b.passable(id);
}

void checkInput(const BlockGrid& blocks, int goalBlock, const FillOptions& options) {
  if (blocks.nodeCount() == 0)
    throw InputError("fill: the block grid is empty");
  if (goalBlock < 1 || goalBlock > blocks.nodeCount())
    throw InputError("fill: goal block " + std::to_string(goalBlock) + " is not in 1.." +
                     std::to_string(blocks.nodeCount()));
  if (!std::isfinite(options.epsilon) || options.epsilon <= 0.0)
    throw InputError("fill: epsilon must be > 0, got " + std::to_string(options.epsilon));
  if (!std::isfinite(options.rampTop))
    throw InputError("fill: rampTop must be finite (0 = derive from the field)");
  if (!std::isfinite(options.literalStep) || options.literalStep < 0.0)
    throw InputError("fill: literalStep must be >= 0 (0 = V1 / 400)");
}

// Strictly above `v`, even when `step` is lost in rounding: max(v + step, nextafter(v)), which is
// v + step whenever that is above v (the next double is then at most v + step).
double above(double v, double step) {
  const double sum = v + step;
  return sum > v ? sum : std::max(sum, std::nextafter(v, std::numeric_limits<double>::infinity()));
}

// reachableFromGoal with a byte per node, from the map's component labels (BlockGrid::component),
// one pass without a search: the goal's node and the passable nodes of its component. An impassable goal node (the planner's
// goal is free, a caller's need not be) joins the components of its passable neighbours.
std::vector<char> reachableNodes(const BlockGrid& blocks, int goalBlock) {
  const int n = blocks.nodeCount();
  std::vector<char> seen(n, 0);
  if (goalBlock < 1 || goalBlock > n)
    return seen;
  std::vector<int> labels;
  if (blocks.passable(goalBlock))
    labels.push_back(blocks.component(goalBlock));
  else
    for (int m : blocks.adjacent(goalBlock))
      if (blocks.passable(m))
        labels.push_back(blocks.component(m));
  if (labels.size() == 1) {
    const int label = labels.front();
    for (int id = 1; id <= n; ++id)
      seen[id - 1] = blocks.component(id) == label;
  } else {
    for (int id = 1; id <= n; ++id)
      seen[id - 1] = blocks.passable(id) && std::find(labels.begin(), labels.end(),
                                                      blocks.component(id)) != labels.end();
  }
  seen[goalBlock - 1] = 1;
  return seen;
}

// std::priority_queue with push / top / pop of (value, node).
class BinaryHeap {
 public:
  bool empty() const { return m_heap.empty(); }
  void push(double v, int item) { m_heap.emplace(v, item); }
  const std::pair<double, int>& top() const { return m_heap.top(); }
  std::pair<double, int> pop() {
    const auto top = m_heap.top();
    m_heap.pop();
    return top;
  }

 private:
  std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>, std::greater<>>
      m_heap;
};

// A first-in first-out queue of (key, node) for keys pushed in nondecreasing order, so front() is
// the least. The consumed front is dropped in one move once it is half the storage.
class SortedFifo {
 public:
  bool empty() const { return m_head == m_items.size(); }
  const std::pair<double, int>& front() const { return m_items[m_head]; }
  void push(double key, int node) {
    assert(m_items.size() == m_head || key >= m_items.back().first);
    m_items.emplace_back(key, node);
  }
  void pop() {
    if (++m_head >= 4096 && 2 * m_head >= m_items.size()) {
      m_items.erase(m_items.begin(), m_items.begin() + std::ptrdiff_t(m_head));
      m_head = 0;
    }
  }

 private:
  std::vector<std::pair<double, int>> m_items;
  std::size_t m_head = 0;
};

// The state of the two ramps (PaperRamp, LiteralRamp): the values, the drain-safe base, the trace.
// The tests compare it with an independent plain implementation (tests/support/reference_fill.h).
class RampFill {
 public:
  RampFill(const BlockGrid& blocks, int goal, const FillOptions& options)
      : m_blocks(blocks),
        m_goal(goal),
        m_reachable(reachableNodes(blocks, goal)),
        m_literal(options.strategy == FillStrategy::LiteralRamp),
        m_raisedAt(blocks.nodeCount(), 0) {
    m_result.values = blocks.values();
    m_result.initialMinima = localMinima(blocks, m_result.values, goal);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    long reachable = 0;
    for (int id = 1; id <= blocks.nodeCount(); ++id) {
      if (!m_reachable[id - 1]) {
        if (blocks.passable(id))
          m_result.unreachable.push_back(id);
        continue;
      }
      ++reachable;
      lo = std::min(lo, blocks.value(id));
      hi = std::max(hi, blocks.value(id));
    }
    const double span = hi > lo ? hi - lo : 1.0;
    m_reach = double(reachable);
    m_gap = std::max(options.epsilon, span / m_reach);
    m_slope = options.slope;
    m_base = m_literal ? blocks.values() : drainSafeFlood();
    double top = hi;
    for (int id = 1; id <= blocks.nodeCount(); ++id)
      if (m_reachable[id - 1])
        top = std::max(top, m_base[id - 1]);
    m_top = options.rampTop != 0.0 ? options.rampTop : top + span;
    m_result.rampTop = m_top;
    m_step = options.literalStep != 0.0 ? options.literalStep : std::abs(m_top) / 400.0;
  }

  // The guard: true (and the cycle recorded) when `id`, the lowest trap, was raised before.
  bool cycles(int id) {
    if (m_raisedAt[id - 1] == 0)
      return false;
    m_result.cycle = FillCycle{id, int(m_result.trace.size()) + 1, m_raisedAt[id - 1],
                               m_result.values[id - 1]};
    return true;
  }

  bool isTrap(int id) const {
    if (id == m_goal || !m_reachable[id - 1])
      return false;
    const double v = m_result.values[id - 1];
    for (int n : m_blocks.adjacent(id))
      if (isNode(m_blocks, n, m_goal) && m_result.values[n - 1] < v)
        return false;
    return true;
  }

  // Raises `id` as iteration k and records the event.
  void raise(int id) {
    const long k = long(m_result.trace.size()) + 1;
    if (k == 1)
      m_lift = std::max(0.0, m_top - m_base[id - 1] - m_gap * 0.5);
    FillEvent e;
    e.k = int(k);
    e.block = id;
    e.before = m_result.values[id - 1];
    e.neighbours.reserve(m_blocks.adjacent(id).size());  // one allocation per event, not four
    for (int n : m_blocks.adjacent(id))
      e.neighbours.emplace_back(n, m_result.values[n - 1]);
    e.after = m_literal ? literalValue(k) : drainSafeValue(id, k);
    m_result.values[id - 1] = e.after;
    m_raisedAt[id - 1] = int(k);
    m_result.trace.push_back(std::move(e));
  }

  double value(int id) const { return m_result.values[id - 1]; }
  FillResult& result() { return m_result; }

 private:
  // PaperRamp: after_k = F(v) + D + g * rho_k.
  double drainSafeValue(int id, long k) const {
    const double rho = m_reach / (2.0 * (m_reach + double(k - 1)));
    return m_base[id - 1] + m_lift + m_gap * rho;
  }

  // LiteralRamp: V1, then each value dV_k = 1.5 * step / (k - 0.5) below the one before.
  double literalValue(long k) {
    m_last = k == 1 ? m_top : m_last - 1.5 * m_step / (double(k) - 0.5);
    return m_last;
  }

  // The flood's edge weight w(c, m) = max(g, slope * distance between the block centres): s or
  // s * sqrt 2.
  class StepWeight {
   public:
    StepWeight(const BlockGrid& blocks, double gap, double slope)
        : m_blocks(blocks),
          m_count(blocks.count()),
          m_cols(blocks.cols()),
          m_straight(std::max(gap, slope * blocks.blockSize() * 1.0)),
          m_diagonal(std::max(gap, slope * blocks.blockSize() * std::sqrt(2.0))) {}
    int blockOf(int node) const { return node <= m_count ? node : m_blocks.blockOf(node); }
    // Whether the step from a node of block `from` to node `to` is diagonal.
    bool diagonal(int from, int to) const { return cornerOnly(from, blockOf(to)); }
    double straightWeight() const { return m_straight; }
    double diagonalWeight() const { return m_diagonal; }

   private:
    // Whether blocks a and b (8-neighbours) touch at a corner only: with 3 or more columns the id
    // difference tells, without a division per edge.
    bool cornerOnly(int a, int b) const {
      if (m_cols >= 3) {
        const int d = b - a;
        return d != 1 && d != -1 && d != m_cols && d != -m_cols;
      }
      return m_blocks.rowOf(a) != m_blocks.rowOf(b) && m_blocks.colOf(a) != m_blocks.colOf(b);
    }
    const BlockGrid& m_blocks;
    int m_count, m_cols;
    double m_straight, m_diagonal;
  };

  // F(n) = max(value(n), min over neighbours c of F(c) + w(c, n)), by Dijkstra from the goal with
  // few distinct edge lengths. Every candidate is either stepped, above(F(c), w) with w one of the two
  // weights, or a node's own value. above() is monotone in F(c), and the flood pops F(c) in
  // nondecreasing order, so the stepped candidates of each weight come in nondecreasing order: a
  // first-in first-out queue per weight holds them sorted (Dijkstra with few distinct edge
  // lengths). Only the candidates set by their own value need a priority queue. The next node is the
  // least of the three fronts.
  std::vector<double> drainSafeFlood() const {
    std::vector<double> f = m_blocks.values();
    const int n = m_blocks.nodeCount();
    std::vector<double> best(n, std::numeric_limits<double>::infinity());
    // Per node: 0 not yet final, 1 final, 2 never entered (impassable, not the goal's). Raw
    // pointers in locals: a store through a char may alias anything, so
    // members would be reloaded after every store.
    std::vector<char> state(n, 0);
    for (int id = 1; id <= n; ++id)
      state[id - 1] = isNode(m_blocks, id, m_goal) ? 0 : 2;
    char* const st = state.data();
    double* const bestOf = best.data();
    const double* const value = m_blocks.values().data();
    const StepWeight weight(m_blocks, m_gap, m_slope);
    BinaryHeap byValue;
    SortedFifo straight, diagonal;
    bestOf[m_goal - 1] = value[m_goal - 1];
    byValue.push(bestOf[m_goal - 1], m_goal);
    for (;;) {
      SortedFifo* fifo = nullptr;
      double fc = std::numeric_limits<double>::infinity();
      int c = 0;
      if (!byValue.empty())
        std::tie(fc, c) = byValue.top();
      for (SortedFifo* q : {&straight, &diagonal})
        if (!q->empty() && (c == 0 || q->front().first < fc)) {
          std::tie(fc, c) = q->front();
          fifo = q;
        }
      if (c == 0)
        break;
      if (fifo)
        fifo->pop();
      else
        byValue.pop();
      if (st[c - 1] == 1 || fc != bestOf[c - 1])
        continue;
      st[c - 1] = 1;
      f[c - 1] = fc;
      const int bc = weight.blockOf(c);
      for (int m : m_blocks.adjacent(c)) {
        if (st[m - 1] != 0)
          continue;
        const bool corner = weight.diagonal(bc, m);
        const double stepped = above(fc, corner ? weight.diagonalWeight() : weight.straightWeight());
        const double own = value[m - 1];
        if (own < stepped) {  // std::max(own, stepped) is stepped
          if (stepped < bestOf[m - 1]) {
            bestOf[m - 1] = stepped;
            (corner ? diagonal : straight).push(stepped, m);
          }
        } else if (own < bestOf[m - 1]) {  // own (never true for a NaN, as with std::max)
          bestOf[m - 1] = own;
          byValue.push(own, m);
        }
      }
    }
    return f;
  }

  const BlockGrid& m_blocks;
  int m_goal;
  std::vector<char> m_reachable;
  bool m_literal = false;
  std::vector<int> m_raisedAt;  // the iteration that raised each node, 0 = not raised
  double m_step = 0.0;          // LiteralRamp: the first step below V1
  double m_last = 0.0;          // LiteralRamp: the last raised value
  double m_top = 0.0;    // V1
  double m_reach = 1.0;  // K
  double m_gap = 0.0;    // g
  double m_slope = 0.0;
  double m_lift = 0.0;         // D
  std::vector<double> m_base;  // F
  FillResult m_result;
};

FillResult paperRampFast(const BlockGrid& blocks, int goal, const FillOptions& options,
                         const StopCondition& stop) {
  RampFill fill(blocks, goal, options);
  // The queued traps: entries (value, id) in a min-heap, top() the paper's choice. A trap that stops
  // being one is unmarked, not erased; its entry is dropped when it comes to the top. An entry is
  // current iff its node is queued at that value (a queued node's value only changes when it is
  // raised, after it left the queue), so the current entries are exactly the ordered set of
  // queued traps, and the lowest of them comes out first, lowest id on ties.
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> traps;
  std::vector<char> queued(blocks.nodeCount(), 0);
  auto refresh = [&](int id) {
    const bool trap = fill.isTrap(id);
    if (trap && !queued[id - 1]) {
      traps.emplace(fill.value(id), id);
      queued[id - 1] = 1;
    } else if (!trap && queued[id - 1]) {
      queued[id - 1] = 0;
    }
  };
  auto dropStale = [&] {
    while (!traps.empty() &&
           (!queued[traps.top().second - 1] || fill.value(traps.top().second) != traps.top().first))
      traps.pop();
  };
  // The first traps: the initial local minima the goal can reach (isTrap's definition), without a
  // second pass over every node.
  for (int id : fill.result().initialMinima)
    refresh(id);
  for (dropStale(); !traps.empty(); dropStale()) {
    if (stop.shouldStop()) {
      fill.result().stopped = true;
      break;
    }
    const int id = traps.top().second;
    if (fill.cycles(id))
      break;
    traps.pop();
    queued[id - 1] = 0;
    fill.raise(id);
    // Only the raised block and its neighbours can have changed status.
    refresh(id);
    for (int n : blocks.adjacent(id))
      refresh(n);
  }
  return std::move(fill.result());
}

FillResult priorityFlood(const BlockGrid& blocks, int goal, const FillOptions& options,
                         const StopCondition& stop) {
  FillResult result;
  result.values = blocks.values();
  result.initialMinima = localMinima(blocks, result.values, goal);
  const std::vector<char> reachable = reachableNodes(blocks, goal);
  for (int id = 1; id <= blocks.nodeCount(); ++id)
    if (!reachable[id - 1] && blocks.passable(id))
      result.unreachable.push_back(id);
  auto& v = result.values;
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  std::vector<char> visited(blocks.nodeCount(), 0);
  visited[goal - 1] = 1;
  open.emplace(v[goal - 1], goal);
  while (!open.empty()) {
    if (stop.shouldStop()) {
      result.stopped = true;
      break;
    }
    const int c = open.top().second;
    open.pop();
    for (int n : blocks.adjacent(c)) {
      if (visited[n - 1] || !isNode(blocks, n, goal))
        continue;
      visited[n - 1] = 1;
      if (v[n - 1] <= v[c - 1]) {
        FillEvent e;
        e.k = int(result.trace.size()) + 1;
        e.block = n;
        e.before = v[n - 1];
        for (int m : blocks.adjacent(n))
          e.neighbours.emplace_back(m, v[m - 1]);
        e.after = above(v[c - 1], options.epsilon);
        v[n - 1] = e.after;
        result.trace.push_back(std::move(e));
      }
      open.emplace(v[n - 1], n);
    }
  }
  return result;
}

}  // namespace

FillStrategy fillStrategyNamed(const std::string& name) {
  if (name == "paper")
    return FillStrategy::PaperRamp;
  if (name == "flood")
    return FillStrategy::PriorityFlood;
  if (name == "literal")
    return FillStrategy::LiteralRamp;
  throw InputError("fill: unknown strategy '" + name + "' (paper, flood or literal)");
}

const char* nameOf(FillStrategy strategy) {
  switch (strategy) {
    case FillStrategy::PaperRamp:
      return "paper";
    case FillStrategy::PriorityFlood:
      return "flood";
    case FillStrategy::LiteralRamp:
      return "literal";
  }
  return "paper";
}

std::vector<bool> reachableFromGoal(const BlockGrid& blocks, int goalBlock) {
  const std::vector<char> seen = reachableNodes(blocks, goalBlock);
  return std::vector<bool>(seen.begin(), seen.end());
}

std::vector<int> localMinima(const BlockGrid& blocks, const std::vector<double>& values,
                             int goalBlock) {
  return descentTraps(
      blocks.nodeCount(), goalBlock, values, [&](int id) { return blocks.adjacent(id); },
      [&](int id) { return isNode(blocks, id, goalBlock); });
}

FillResult fillBlocks(const BlockGrid& blocks, int goalBlock, const FillOptions& options,
                      const StopCondition& stop) {
  checkInput(blocks, goalBlock, options);
  if (options.strategy == FillStrategy::PriorityFlood)
    return priorityFlood(blocks, goalBlock, options, stop);
  return paperRampFast(blocks, goalBlock, options, stop);
}

}  // namespace bd
