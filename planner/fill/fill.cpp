// SPDX-License-Identifier: MIT
// Backfilling local-minimum blocks.
//
// The block graph: nodes are the passable nodes of the BlockGrid (blocks, or with Free
// connectivity the free parts of blocks) and the goal's node; edges are BlockGrid::neighbours()
// between them (Geometric: every existing 8-neighbour; Free: the connected parts). An impassable
// block is never compared against, raised or stepped into.
//
// Pockets unreachable from the goal: a breadth-first search from the goal's block over the graph
// marks what can reach it at all. Passable blocks it misses are reported in FillResult::unreachable
// and left as they are: no amount of filling can give them a route, so they are never candidates
// (looping on them is what makes a naive fill run forever).
//
// A trap is a reachable block, not the goal's, with no strictly lower neighbour. The paper says
// "strictly lower than all neighbours"; a block equal to its lowest neighbour gives the descent no
// strictly decreasing step either, so ties count as traps here (on a field without ties the two
// definitions agree).
//
// PaperRamp, as the flowchart: k = 1, 2, ...: take the trap with the lowest value (then the lowest
// id), raise it, search again, until no trap remains. The first raised block gets the ramp top V1
// (FillOptions::rampTop, or when 0: the highest reachable block value or base value F (below),
// whichever is higher, + the reachable value range; the paper raises block 55 to 1000 on a field
// whose free blocks span 40..100: rampTop = 1000 reproduces that), each later block a strictly
// smaller boost dV_{k+1} < dV_k.
//
// Where this departs from the letter of the paper, and why. Taken literally (block k set to a fixed
// value a little below block k-1's), a block whose neighbours were all raised before it is set
// below all of them and is a trap again, for ever: a model of the literal rule looped on nested
// U's, mazes, clutter and narrow gaps at s = 10. Putting it "just above its lowest neighbour"
// instead terminates, but inverting a dead-end corridor that way takes O(L^2) raises (measured:
// 50 raises per block on small mazes). So the boost is added to a drain-safe base instead of to
// the block's own value:
//   F    = the least function >= the block values in which every node but the goal's has a
//          neighbour at least w lower: F(n) = max(value(n), min over neighbours c of F(c) + w(c,
//          n)), by Dijkstra from the goal. w(c, n) = max(g, slope * d(c, n)), d the distance
//          between the block centres (s or s * sqrt 2), g = max(epsilon, S / K), S = reachable
//          value range, K = reachable node count. With slope = a (what the planner passes) a filled
//          basin slopes towards its exits as the attraction a * distance would, so the descent
//          leaves it by the exit that is nearest in value plus a * distance, not merely by the
//          lowest one (this is what keeps the paths short: on the property test's 445 maps the
//          worst path / any- angle reference ratio went from 1.80 with w = g to 1.24);
//   after_k = F(v) + D + g * rho_k,  rho_k = K / (2 (K + k - 1)) in (0, 1/2], strictly decreasing;
//   D    = max(0, V1 - F(v_1) - g / 2), so the first raised block lands exactly on V1 (above it
//          when a given V1 is below F(v_1) + g / 2).
// The boost dV_k = D + g rho_k is strictly decreasing. A raised block v stays above its flood
// parent p (F(p) <= F(v) - w <= F(v) - g) for good: p unraised is <= F(p) <= F(v) - g; p raised is
// <= F(p) + D + g / 2 < F(v) + D. So a raised block is never a trap again: every block is raised at
// most once, the fill ends after at most K - 1 iterations, and at the end no trap remains, which is
// the guarantee: from every reachable block the step to the lowest neighbour strictly decreases and
// ends at the goal. The shape is the paper's: the trap region becomes a plateau about D above its
// spill level, sloping down towards its exit (F's steps), with the paper's lowest-first order.
//
// LiteralRamp, the published rule taken literally: the same lowest-first order, the first raised
// block set to V1 (the same V1 as PaperRamp's, without the drain-safe base), each later one to a
// value a little below the previous one: after_1 = V1, after_k = after_(k-1) - dV_k with
// dV_k = 1.5 * literalStep / (k - 0.5) (literalStep 0: V1 / 400). That is the paper's 1000, 997.5,
// 996.0 on map 4 with V1 = 1000 (dV = 2.5, 1.5, then 1.07, 0.83, ...: strictly decreasing, as the
// paper's boosts; on the re-created map4 the blocks are 55, 45 and 56, where the paper names 55,
// 56 and 57). A harmonic step rather than a geometric one: the drop grows like log k, so after
// thousands of raises the values are still distinct in double precision (a geometric series
// converges and its steps fall below one ulp of V1 within 70 raises on the office map). Nothing
// stops a block whose neighbours were all raised before it from being set below all of them: it is
// a trap again, the lowest trap left once the unraised ones are gone, and the flowchart would raise
// it again, lower, for ever. The guard: when the lowest trap is a block raised before, the fill
// stops and FillResult::cycle names the block, the iteration and when it was raised.
//
// PriorityFlood (Barnes, Lehman, Mulla 2014, with epsilon): from the goal's block, pop the lowest
// open block, and raise each unvisited neighbour that is not strictly above it to its value +
// epsilon. Every block is raised at most once; O(B log B).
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
