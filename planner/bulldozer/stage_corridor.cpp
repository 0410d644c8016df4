// SPDX-License-Identifier: MIT
#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <span>
#include <vector>

#include "planner/blocks/block_landmarks.h"
#include "planner/bulldozer/comfort_edges.h"
#include "planner/bulldozer/map_cache.h"
#include "planner/bulldozer/stages.h"

namespace bd {
namespace {

// With a clearance cost, how much longer than the chain taken a chain that keeps the clearance may
// be and still be built (preferTheClearance).
constexpr double kUncomfortableDescent = 2.0;

// Where a corridor passes a node: the start and the goal in their own nodes, else the mean of
// the node's free pixels.
Point2 nodePoint(const PipelineState& s, int node) {
  const BulldozerArtifacts& a = *s.artifacts;
  if (node == a.startBlock)
    return s.problem.start;
  if (node == a.goalBlock)
    return s.problem.goal;
  return a.blocks.centre(node);
}

double corridorLength(const PipelineState& s, const std::vector<int>& nodes) {
  double length = 0.0;
  for (std::size_t k = 1; k < nodes.size(); ++k)
    length += distance(nodePoint(s, nodes[k - 1]), nodePoint(s, nodes[k]));
  return length;
}

// What no chain from a node to the goal's node can be shorter than: the straight line, and the
// landmarks' bound on the centre-to-centre chain less how far the goal is from its node's centre
// (the last edge ends at the goal, not at the centre). Consistent, as each of the two is.
struct ToGoal {
  const BlockLandmarks& landmarks;
  int goalNode;
  Point2 goal;
  double goalOffset;  // |goal - centre of the goal's node|

  double operator()(int node, Point2 at) const {
    const double dx = at.x - goal.x, dy = at.y - goal.y;
    return std::max(std::sqrt(dx * dx + dy * dy),
                    landmarks.lowerBound(node, goalNode) - goalOffset);
  }
};

// The queue's weight on the heuristic (weighted A*): the chain found is at most 2 % longer than the
// shortest (the landmarks' bound is a few percent low on a big map, so the plain A* expands most
// of the ellipse; weighted, about 40 % of it on the warehouse). Pruning keeps the plain bound, so
// every chain worth taking can still be found.
constexpr double kHeuristicWeight = 1.02;

// A short chain of nodes from the start's to the goal's on the block graph (within
// kHeuristicWeight of the shortest), an edge costing the distance between the two nodes' points:
// weighted A* with `h`, on the edges `comfort` keeps (all when null). Chains that cannot be shorter
// than `worthIt` are not followed: empty when there is none (or when stopped), so the search only
// covers the chains that would be taken. `expanded`: the nodes taken from the queue.
std::vector<int> shortestCorridor(const PipelineState& s, const ToGoal& h, double worthIt,
                                  const ComfortEdges* comfort, CorridorBuffers& b, int& expanded) {
  const BulldozerArtifacts& a = *s.artifacts;
  const BlockGrid& blocks = a.blocks;
  b.begin(static_cast<std::size_t>(blocks.nodeCount()) + 1);
  const unsigned now = b.stamp;
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  b.g[a.startBlock] = 0.0;
  b.parent[a.startBlock] = 0;
  b.reached[a.startBlock] = now;
  open.push({h(a.startBlock, s.problem.start), a.startBlock});
  while (!open.empty()) {
    if (s.stop.shouldStop())
      return {};
    const int u = open.top().second;
    open.pop();
    if (b.closed[u] == now)
      continue;
    b.closed[u] = now;
    ++expanded;
    if (u == a.goalBlock)
      break;
    const std::span<const int> next = blocks.adjacent(u);
    const std::span<const double> length = h.landmarks.edgeLengths(u);
    for (std::size_t i = 0; i < next.size(); ++i) {
      const int v = next[i];
      if (b.closed[v] == now || !(length[i] < std::numeric_limits<double>::infinity()))
        continue;  // done, or impassable
      if (comfort && !comfort->comfortable(u, v))
        continue;  // no step across keeps the clearance
      // Centre to centre, but from the start and into the goal, as corridorLength measures.
      const double step = u == a.startBlock || v == a.goalBlock
                              ? distance(nodePoint(s, u), nodePoint(s, v))
                              : length[i];
      const double tentative = b.g[u] + step;
      if (b.reached[v] != now) {
        b.reached[v] = now;
        b.g[v] = std::numeric_limits<double>::infinity();
        b.h[v] = h(v, nodePoint(s, v));  // once per node reached
      } else if (tentative >= b.g[v]) {
        continue;
      }
      if (tentative + b.h[v] >= worthIt)
        continue;  // no chain through v is worth taking
      b.g[v] = tentative;
      b.parent[v] = u;
      open.push({tentative + kHeuristicWeight * b.h[v], v});
    }
  }
  if (b.closed[a.goalBlock] != now)
    return {};
  std::vector<int> chain;
  for (int n = a.goalBlock; n != 0; n = b.parent[n])
    chain.push_back(n);
  std::reverse(chain.begin(), chain.end());
  return chain;
}

// With a clearance cost: when the chain taken (`chosen`, `length` centre to centre) crosses an
// edge that does not keep the clearance (comfort_edges.h), the shortest chain on the edges that
// do, if it is less than kUncomfortableDescent times as long. Its path is built, and the taut
// stage builds the chosen one's too and keeps the shorter (retryCorridor; the descent's, when
// chosen, through retryDescent).
StageOutcome preferTheClearance(PipelineState& s, const ToGoal& h, std::vector<int> chosen,
                                double length) {
  BulldozerArtifacts& a = *s.artifacts;
  const ComfortEdges& comfort = s.cache->comfortEdges(s.cost->wantPx());
  if (comfort.topologyKey() != a.blocks.topologyKey() || comfort.comfortable(chosen))
    return StageOutcome::Continue;
  const double worthIt = length * kUncomfortableDescent;
  int expanded = 0;
  const std::vector<int> kept =
      shortestCorridor(s, h, worthIt, &comfort, s.cache->corridorBuffers(), expanded);
  s.result.diagnostics["corridor_comfort_expanded"] = expanded;
  if (s.stop.shouldStop())
    return s.stopped();
  if (kept.empty())
    return StageOutcome::Continue;
  s.result.diagnostics["corridor_comfort_px"] = corridorLength(s, kept);
  const bool descent = a.corridor.empty();
  a.corridor = kept;
  if (descent)
    s.retryDescent = true;  // the descent's own build, as retryDescent builds it
  else
    s.retryCorridor = std::move(chosen);
  return StageOutcome::Continue;
}

}  // namespace

// Not in the paper (issue #25): the descent fixes the corridor before any length is known, and a
// taut path cannot leave its corridor. The shortest chain on the block graph (a lower bound for the
// corridor's length, up to the nodes' points) is compared with the descent's; when the descent's is
// longer by more than kCorridorMargin the path is built through the shorter chain instead (the
// descent itself stays in the artifacts, for the views). Free connectivity only: there a step joins
// two nodes by free space, so any chain is a corridor.
StageOutcome corridorStage(PipelineState& s) {
  if (!s.settings.corridor)
    return StageOutcome::Continue;
  BulldozerArtifacts& a = *s.artifacts;
  if (s.stuck || a.blocks.connectivity() != Connectivity::Free || a.descent.size() < 3)
    return StageOutcome::Continue;
  const double descentLength = corridorLength(s, a.descent);
  const double worthIt = descentLength / (1.0 + kCorridorMargin);
  // A lower bound for every chain (the landmarks', less how far start and goal are from their
  // nodes' centres): when even that is not worth it, no search (the same answer, for the price of
  // one look at the landmarks).
  const ToGoal h{s.cache->blockLandmarks(), a.goalBlock, s.problem.goal,
                 distance(s.problem.goal, a.blocks.centre(a.goalBlock))};
  const double startOffset = distance(s.problem.start, a.blocks.centre(a.startBlock));
  const double lowerBound =
      std::max(distance(s.problem.start, s.problem.goal),
               h.landmarks.lowerBound(a.startBlock, a.goalBlock) - h.goalOffset - startOffset);
  s.result.diagnostics["corridor_lower_bound_px"] = lowerBound;
  int expanded = 0;
  const std::vector<int> shortest =
      lowerBound < worthIt
          ? shortestCorridor(s, h, worthIt, nullptr, s.cache->corridorBuffers(), expanded)
          : std::vector<int>{};
  s.result.diagnostics["corridor_expanded"] = expanded;
  if (s.stop.shouldStop())
    return s.stopped();
  const double bound = shortest.empty() ? descentLength : corridorLength(s, shortest);
  s.result.diagnostics["corridor_descent_px"] = descentLength;
  s.result.diagnostics["corridor_bound_px"] = bound;
  const bool switched = !shortest.empty() && descentLength > bound * (1.0 + kCorridorMargin);
  s.result.diagnostics["corridor_switched"] = switched ? 1 : 0;
  if (switched)
    a.corridor = shortest;
  // The chains' lengths rank the corridors, not their taut paths: within kCorridorRetryMargin the
  // taut stage builds both and keeps the shorter (the switch can be undone).
  s.retryDescent =
      switched && s.settings.taut && descentLength <= bound * (1.0 + kCorridorRetryMargin);
  if (s.cost->active() && s.settings.taut)
    return preferTheClearance(s, h, switched ? shortest : a.descent,
                              switched ? bound : descentLength);
  return StageOutcome::Continue;
}

}  // namespace bd
