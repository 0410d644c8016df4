// SPDX-License-Identifier: MIT
#include "planner/blocks/block_landmarks.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

namespace bd {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Centre-to-centre distances from `source` to every node (index id - 1).
void dijkstra(const BlockGrid& g, int source, double* dist) {
  const int n = g.nodeCount();
  std::fill(dist, dist + n, kInf);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  dist[source - 1] = 0.0;
  open.push({0.0, source});
  while (!open.empty()) {
    const auto [d, u] = open.top();
    open.pop();
    if (d > dist[u - 1])
      continue;
    const Point2 pu = g.centre(u);
    for (int v : g.adjacent(u)) {
      if (!g.passable(v))
        continue;
      const double nd = d + distance(pu, g.centre(v));
      if (nd < dist[v - 1]) {
        dist[v - 1] = nd;
        open.push({nd, v});
      }
    }
  }
}

}  // namespace

BlockLandmarks::BlockLandmarks(const BlockGrid& g, int count) : m_nodes(g.nodeCount()) {
  if (m_nodes == 0 || count <= 0)
    return;
  // The largest component, and one of its nodes to start from.
  std::vector<int> size;
  for (int id = 1; id <= m_nodes; ++id)
    if (g.passable(id)) {
      const int c = g.component(id);
      if (c >= static_cast<int>(size.size()))
        size.resize(static_cast<std::size_t>(c) + 1, 0);
      ++size[c];
    }
  if (size.empty())
    return;
  const int largest = static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
  int seed = 0;
  for (int id = 1; id <= m_nodes && !seed; ++id)
    if (g.passable(id) && g.component(id) == largest)
      seed = id;
  if (!seed)
    return;
  // Farthest-first: each landmark is the node farthest (by the least distance to those chosen)
  // from the ones before; the seed only picks the first.
  std::vector<double> nearest(static_cast<std::size_t>(m_nodes), kInf), scratch(nearest.size());
  dijkstra(g, seed, scratch.data());
  auto farthest = [&](const std::vector<double>& d) {
    int best = 0;
    double far = -1.0;
    for (int id = 1; id <= m_nodes; ++id)
      if (d[id - 1] < kInf && d[id - 1] > far) {
        far = d[id - 1];
        best = id;
      }
    return best;
  };
  int next = farthest(scratch);
  m_distance.reserve(static_cast<std::size_t>(count) * m_nodes);
  for (int k = 0; k < count && next; ++k) {
    m_landmarks.push_back(next);
    m_distance.resize(static_cast<std::size_t>(k + 1) * m_nodes);
    double* d = m_distance.data() + static_cast<std::size_t>(k) * m_nodes;
    dijkstra(g, next, d);
    for (int i = 0; i < m_nodes; ++i)
      nearest[i] = std::min(nearest[i], d[i]);
    next = farthest(nearest);
    if (next && nearest[next - 1] == 0.0)
      break;  // every reached node is a landmark already
  }
}

double BlockLandmarks::lowerBound(int u, int v) const {
  double bound = 0.0;
  for (std::size_t k = 0; k < m_landmarks.size(); ++k) {
    const double* d = m_distance.data() + k * static_cast<std::size_t>(m_nodes);
    const double du = d[u - 1], dv = d[v - 1];
    if (du < kInf && dv < kInf)
      bound = std::max(bound, std::abs(du - dv));
  }
  // The sums were added in another order than the chain's own: a hair below, never above.
  return std::max(0.0, bound * (1.0 - 1e-12) - 1e-9);
}

}  // namespace bd
