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
  m_edgeStart.reserve(static_cast<std::size_t>(m_nodes) + 1);
  m_edgeStart.push_back(0);
  for (int u = 1; u <= m_nodes; ++u) {
    for (int v : g.adjacent(u))
      m_edges.push_back(g.passable(v) ? distance(g.centre(u), g.centre(v)) : kInf);
    m_edgeStart.push_back(m_edges.size());
  }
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
  std::vector<double> nearest(static_cast<std::size_t>(m_nodes), kInf), d(nearest.size());
  dijkstra(g, seed, d.data());
  auto farthest = [&](const std::vector<double>& from) {
    int best = 0;
    double far = -1.0;
    for (int id = 1; id <= m_nodes; ++id)
      if (from[id - 1] < kInf && from[id - 1] > far) {
        far = from[id - 1];
        best = id;
      }
    return best;
  };
  int next = farthest(d);
  std::vector<std::vector<double>> columns;
  while (static_cast<int>(columns.size()) < count && next) {
    m_landmarks.push_back(next);
    dijkstra(g, next, d.data());
    columns.push_back(d);
    for (std::size_t i = 0; i < nearest.size(); ++i)
      nearest[i] = std::min(nearest[i], d[i]);
    next = farthest(nearest);
    if (next && nearest[next - 1] == 0.0)
      break;  // every reached node is a landmark already
  }
  m_count = static_cast<int>(columns.size());
  m_distance.resize(static_cast<std::size_t>(m_nodes) * m_count);
  for (int k = 0; k < m_count; ++k)
    for (int i = 0; i < m_nodes; ++i)
      m_distance[static_cast<std::size_t>(i) * m_count + k] = columns[k][i];
}

}  // namespace bd
