// SPDX-License-Identifier: MIT
// The two rules every user of the block graph shares (the fill, the planner's descent, the views),
// written once over any graph: `neighbours(id)` gives a node's neighbours in ascending id and
// `enterable(id)` whether the descent may step there (a passable node, or the goal's).
#pragma once

#include <vector>

namespace bd {

// Nodes 1..count, not the goal's, that `enterable` admits and that have no strictly lower
// enterable neighbour: the traps of the descent (ascending id).
template <class Neighbours, class Enterable>
std::vector<int> descentTraps(int count, int goal, const std::vector<double>& values,
                              Neighbours&& neighbours, Enterable&& enterable) {
  std::vector<int> out;
  for (int id = 1; id <= count; ++id) {
    if (id == goal || !enterable(id))
      continue;
    bool lowerStep = false;
    for (int n : neighbours(id))
      if (enterable(n) && values[n - 1] < values[id - 1]) {
        lowerStep = true;
        break;
      }
    if (!lowerStep)
      out.push_back(id);
  }
  return out;
}

// The steepest descent from `start`: step to the lowest enterable neighbour that is strictly
// lower (lowest id on ties), until `goal` or a node with no lower step (a trap). Both ends
// included. Every step strictly decreases, so no node repeats. `stopped()` is asked before every
// step; when it says so the walk ends where it is.
template <class Neighbours, class Enterable, class Stopped>
std::vector<int> steepestDescent(int start, int goal, const std::vector<double>& values,
                                 Neighbours&& neighbours, Enterable&& enterable,
                                 Stopped&& stopped) {
  std::vector<int> path{start};
  while (path.back() != goal && !stopped()) {
    const int at = path.back();
    int next = 0;
    for (int n : neighbours(at))
      if (enterable(n) && values[n - 1] < values[at - 1] &&
          (next == 0 || values[n - 1] < values[next - 1]))
        next = n;
    if (next == 0)
      break;
    path.push_back(next);
  }
  return path;
}

}  // namespace bd
