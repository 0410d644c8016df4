// SPDX-License-Identifier: MIT
// Writes an optimizer's rounds into an OptimizerHistory when the caller asked for one; with none
// every call returns at once, so normal planning pays a test of a null pointer per round.
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

#include "planner/optimizers/budgeted_objective.h"
#include "planner/optimizers/optimizer_history.h"

namespace bd {

class HistoryRecorder {
 public:
  HistoryRecorder(OptimizerHistory* history, const char* optimizer) : m_history(history) {
    if (m_history) {
      m_history->optimizer = optimizer;
      m_history->rounds.clear();
    }
  }
  explicit operator bool() const { return m_history != nullptr; }

  // One round: the first `count` agents and their fitness, the leaders best first, and the best
  // so far and the evaluations from `eval`.
  void round(const std::vector<Point2>& agents, const std::vector<double>& fitness,
             std::size_t count, std::vector<Point2> leaders, const BudgetedObjective& eval) {
    if (!m_history)
      return;
    const OptimizerResult best = eval.result();
    record(agents, fitness, count, std::move(leaders), best.best, best.value, best.evaluations);
  }

  void record(const std::vector<Point2>& agents, const std::vector<double>& fitness,
              std::size_t count, std::vector<Point2> leaders, Point2 best, double bestValue,
              int evaluations) {
    if (!m_history)
      return;
    OptimizerRound r;
    r.agents.assign(agents.begin(), agents.begin() + static_cast<std::ptrdiff_t>(count));
    r.fitness.assign(fitness.begin(), fitness.begin() + static_cast<std::ptrdiff_t>(count));
    r.leaders = std::move(leaders);
    r.best = best;
    r.bestValue = bestValue;
    r.evaluations = evaluations;
    m_history->rounds.push_back(std::move(r));
  }

 private:
  OptimizerHistory* m_history;
};

}  // namespace bd
