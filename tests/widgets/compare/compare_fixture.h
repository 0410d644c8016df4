// SPDX-License-Identifier: MIT
// The Compare dock's tests: a document and canvas, a ComparePanel on them (ComparePanelFixture),
// a wait for its run to end, and the path figures computed here from the path alone (not through path_metrics), so the
// table is checked against an independent computation.
#pragma once

#include <gtest/gtest.h>

#include <QEventLoop>
#include <QTimer>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "planner/core/occupancy_grid.h"
#include "tests/widgets/scripted_prompter.h"
#include "widgets/canvas/map_canvas.h"
#include "widgets/compare/compare_panel.h"
#include "widgets/document/map_document.h"

namespace bd::test {

// Waits until `panel`'s run ends; false when it did not within `timeoutMs`.
inline bool waitForRun(ComparePanel& panel, int timeoutMs = 120000) {
  if (!panel.isRunning())
    return true;
  QEventLoop loop;
  bool done = false;
  QObject::connect(&panel, &ComparePanel::runFinished, &loop, [&] {
    done = true;
    loop.quit();
  });
  QTimer::singleShot(timeoutMs, &loop, &QEventLoop::quit);
  loop.exec();
  return done;
}

// The start of the panel tests: a 40 x 30 free map (the start bottom left, the goal top right), a
// canvas on it fitted to 416 x 316 and, after make(), a panel whose planners `factory` makes.
class ComparePanelFixture : public ::testing::Test {
 protected:
  void make(PlanWorker::Factory factory) {
    m_doc.load(OccupancyGrid(40, 30), {1.5, 28.5}, {38.5, 1.5}, "bulldozer", {}, {});
    m_canvas = std::make_unique<MapCanvas>(&m_doc);
    m_canvas->resize(416, 316);
    m_canvas->fitToWindow();
    m_panel =
        std::make_unique<ComparePanel>(&m_doc, m_canvas.get(), &m_prompter, std::move(factory));
  }
  // Ticks `ids`, runs them and waits for the end.
  void runToEnd(const std::vector<std::string>& ids) {
    m_panel->setTicked(ids);
    ASSERT_TRUE(m_panel->run());
    ASSERT_TRUE(waitForRun(*m_panel));
  }

  MapDocument m_doc;
  std::unique_ptr<MapCanvas> m_canvas;
  ScriptedPrompter m_prompter;
  std::unique_ptr<ComparePanel> m_panel;
};

inline double summedLength(const Path& path) {
  double sum = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i)
    sum += std::hypot(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y);
  return sum;
}

// Heading changes at the interior waypoints (zero-length steps skipped): the count of those above
// 1e-6 rad and their sum.
struct Turning {
  int turns = 0;
  double totalRad = 0.0;
};
inline Turning turningOf(const Path& path) {
  Turning t;
  std::vector<double> headings;
  for (std::size_t i = 1; i < path.size(); ++i)
    if (path[i].x != path[i - 1].x || path[i].y != path[i - 1].y)
      headings.push_back(std::atan2(path[i].y - path[i - 1].y, path[i].x - path[i - 1].x));
  for (std::size_t i = 1; i < headings.size(); ++i) {
    const double turn =
        std::abs(std::remainder(headings[i] - headings[i - 1], 2 * std::numbers::pi));
    if (turn > 1e-6) {
      ++t.turns;
      t.totalRad += turn;
    }
  }
  return t;
}

// The least distance from the path to a blocked pixel's square (free pixels only are free), by
// brute force over every blocked pixel at the waypoints and every 0.05 px along each segment; 0
// outside the map, infinity without blocked pixels.
inline double bruteForceClearance(const OccupancyGrid& map, const Path& path) {
  std::vector<Cell> blocked;
  for (int r = 0; r < map.height(); ++r)
    for (int c = 0; c < map.width(); ++c)
      if (!map.isFree(c, r))
        blocked.push_back({c, r});
  double best = std::numeric_limits<double>::infinity();
  auto visit = [&](Point2 p) {
    if (p.x < 0 || p.y < 0 || p.x > map.width() || p.y > map.height()) {
      best = 0.0;
      return;
    }
    for (const Cell& b : blocked) {
      const double dx = std::max(0.0, std::abs(p.x - (b.col + 0.5)) - 0.5);
      const double dy = std::max(0.0, std::abs(p.y - (b.row + 0.5)) - 0.5);
      best = std::min(best, std::hypot(dx, dy));
    }
  };
  for (std::size_t i = 0; i < path.size(); ++i) {
    visit(path[i]);
    if (i + 1 == path.size())
      break;
    const Point2 a = path[i], b = path[i + 1];
    const int n = static_cast<int>(std::ceil(std::hypot(b.x - a.x, b.y - a.y) / 0.05));
    for (int k = 1; k < n; ++k)
      visit({a.x + (b.x - a.x) * k / n, a.y + (b.y - a.y) * k / n});
  }
  return best;
}

// One CSV line split into fields (RFC 4180 quotes).
inline QStringList splitCsvLine(const QString& line) {
  QStringList fields;
  QString field;
  bool quoted = false;
  for (int i = 0; i < line.size(); ++i) {
    const QChar c = line[i];
    if (quoted) {
      if (c == QLatin1Char('"') && i + 1 < line.size() && line[i + 1] == QLatin1Char('"')) {
        field += c;
        ++i;
      } else if (c == QLatin1Char('"')) {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == QLatin1Char('"')) {
      quoted = true;
    } else if (c == QLatin1Char(',')) {
      fields << field;
      field.clear();
    } else {
      field += c;
    }
  }
  fields << field;
  return fields;
}

}  // namespace bd::test
