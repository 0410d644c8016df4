// SPDX-License-Identifier: MIT
// Inside one block of the descent: the block's field as the background, the optimizer's population
// at one round (the rest of the pack lighter, the leaders — GWO's alpha, beta and delta, PSO's
// swarm best, ... — marked apart), the best point so far, and below a convergence plot (best value
// against round, the current round marked). The plotting library stays behind this header.
#pragma once

#include <QImage>
#include <QWidget>
#include <memory>
#include <vector>

#include "planner/core/grid2d.h"
#include "planner/bulldozer/construction_record.h"
#include "widgets/common/retranslator.h"

namespace bd {

class BlockSearchView : public QWidget {
  Q_OBJECT

 public:
  explicit BlockSearchView(QWidget* parent = nullptr);
  ~BlockSearchView() override;

  // The search to show and the field around its block: `background` samples the potential over
  // `area` (the block and a margin), cell (i, j) at x0 + (i + 0.5) * width / cols, likewise for y.
  // `rounds`: the convergence plot's x axis spans rounds 0..rounds - 1 (the whole run's longest
  // search, so the axis stays put from one block to the next; at least this search's).
  void setSearch(const BlockSearch& search, const Grid2D<double>& background,
                 const BlockGrid::Rect& area, int rounds = 0);
  // The convergence plot's x range (rounds), for tests.
  std::pair<double, double> roundRange() const;
  // Round r of the search's history (clamped).
  void setRound(int r);
  int round() const;

  // What is drawn now, for tests: the agents that are not leaders, the leaders (best first), the
  // best point, and the convergence curve (round, best value).
  const std::vector<Point2>& shownPack() const;
  const std::vector<Point2>& shownLeaders() const;
  Point2 shownBest() const;
  const std::vector<std::pair<double, double>>& convergence() const;

  QImage renderPlots(QSize size) const;

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void fitSquare();
  Retranslator m_texts;
  struct Impl;
  std::unique_ptr<Impl> m_impl;
  void refresh();
};

}  // namespace bd
