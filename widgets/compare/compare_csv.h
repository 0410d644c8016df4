// SPDX-License-Identifier: MIT
// The comparison as CSV, one line per planner run, every figure at full precision (17 significant
// digits: it reads back to the same double), written atomically (QSaveFile) so a failed export
// leaves an existing file as it was. Columns:
//   planner,status,length_px,length_m,time_ms,min_clearance_px,min_clearance_m,turns,
//   smoothness_rad_per_m,message,time_min_ms,time_max_ms,runs
// time_ms is the median of the timed runs, time_min_ms and time_max_ms their least and greatest,
// runs how many there were (the warm-up run not counted); planner is the entry's id
// ("bulldozer-gwo"), status PlanStatus's name ("LocalMinimum"); a failed plan leaves its path
// figures empty; an infinite clearance (no obstacle) is "inf".
#pragma once

#include <QString>
#include <vector>

#include "widgets/compare/compare_row.h"

namespace bd {

QString compareCsv(const std::vector<CompareRow>& rows);

// Empty on success, else the problem (translated, naming the file).
QString saveCompareCsv(const std::vector<CompareRow>& rows, const QString& file);

}  // namespace bd
