// SPDX-License-Identifier: MIT
#include "app/cli/bench_maps.h"

#include <QFileInfo>
#include <cmath>
#include <utility>

#include "app/cli/bench_table.h"
#include "app/cli/cli_common.h"
#include "planner/core/input_error.h"

namespace bd::cli {

std::string successText(const Measurement& m) {
  return std::to_string(m.successes) + "/" + std::to_string(m.runs);
}

PaperMap loadPaperMap(const QString& path) {
  LoadedMap loaded = loadMapForCli(path);
  if (!loaded.start || !loaded.goal)
    throw InputError(path.toStdString() + ": the map has no default start and goal");
  PaperMap m;
  m.name = QFileInfo(path).baseName().toStdString();
  m.grid = std::make_shared<const OccupancyGrid>(std::move(loaded.grid));
  m.start = *loaded.start;
  m.goal = *loaded.goal;
  return m;
}

std::vector<std::string> measurementCells(const Measurement& m) {
  return {successText(m),       fixed(m.lengthMedian, 2),
          timeMs(m.timeMedian), timeMs(m.timeP95),
          timeMs(m.firstMs),    m.failure.empty() ? "" : "first failure: " + m.failure};
}

std::string ratio(double other, double bulldozer) {
  if (!std::isfinite(other) || !std::isfinite(bulldozer) || bulldozer <= 0)
    return "-";
  return fixed(other / bulldozer, 2) + "x";
}

}  // namespace bd::cli
