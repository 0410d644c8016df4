// SPDX-License-Identifier: MIT
#include "planner/link/mission_csv.h"

#include <charconv>

#include "planner/link/mission_items.h"

namespace bd::mav {

namespace {

void appendNumber(std::string& out, double value) {
  char buffer[32];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, end);
}

}  // namespace

std::string formatMissionCsv(const std::vector<MissionItemInt>& mission) {
  std::string out = "seq,x,y\n";
  const std::vector<Point2> points = worldPathOf(mission);
  for (std::size_t i = 0; i < points.size(); ++i) {
    out += std::to_string(mission[i].seq);
    out += ',';
    appendNumber(out, points[i].x);
    out += ',';
    appendNumber(out, points[i].y);
    out += '\n';
  }
  return out;
}

}  // namespace bd::mav
