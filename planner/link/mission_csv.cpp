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

std::string formatMissionCsv(const std::vector<MissionItemInt>& mission,
                             const MissionEncoding& encoding) {
  std::string out = "seq,x,y\n";
  for (const MissionItemInt& item : mission) {
    if (pathIndexOfSeq(item.seq, encoding) < 0)
      continue;  // ArduPilot's home
    const Point2 p = worldPointOf(item, encoding.datum);
    out += std::to_string(item.seq);
    out += ',';
    appendNumber(out, p.x);
    out += ',';
    appendNumber(out, p.y);
    out += '\n';
  }
  return out;
}

}  // namespace bd::mav
