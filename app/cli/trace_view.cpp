// SPDX-License-Identifier: MIT
#include "app/cli/trace_view.h"

#include <algorithm>
#include <cstdio>
#include <istream>
#include <ostream>
#include <sstream>

namespace bd::cli {

std::string describeStep(const BlockGrid& blocks, const TraceCursor& cursor) {
  char buf[160];
  const FillEvent* e = cursor.event(cursor.step());
  if (cursor.stepCount() == 0)
    return "No local minimum: nothing to fill";
  if (!e) {
    std::snprintf(buf, sizeof buf, "Step 0 of %d: before the fill", cursor.stepCount());
  } else {
    const int block = blocks.blockOf(e->block);
    const std::string part =
        block != e->block ? " (its part node " + std::to_string(e->block) + ")" : "";
    std::snprintf(buf, sizeof buf, "Step %d of %d: block %d%s raised %.1f -> %.1f", e->k,
                  cursor.stepCount(), block, part.c_str(), e->before, e->after);
  }
  return buf;
}

std::string renderBlockWindow(const BlockGrid& blocks, const TraceCursor& cursor, int centre,
                              int goalBlock, int radius) {
  if (centre < 1 || centre > blocks.nodeCount())
    return {};
  const int r0 = std::max(0, blocks.rowOf(centre) - radius);
  const int r1 = std::min(blocks.rows() - 1, blocks.rowOf(centre) + radius);
  const int c0 = std::max(0, blocks.colOf(centre) - radius);
  const int c1 = std::min(blocks.cols() - 1, blocks.colOf(centre) + radius);
  const int raised = cursor.raisedBlock();
  const int raisedBlock = raised ? blocks.blockOf(raised) : 0;
  const int goal = goalBlock ? blocks.blockOf(goalBlock) : 0;
  const auto& values = cursor.values();
  std::ostringstream out;
  char cell[32];
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      const int id = blocks.id(r, c);
      const char mark = id == raisedBlock      ? '*'
                        : id == goal           ? 'G'
                        : !blocks.passable(id) ? '#'
                                               : ' ';
      std::snprintf(cell, sizeof cell, "%8d%c", id, mark);
      out << cell;
    }
    out << '\n';
    for (int c = c0; c <= c1; ++c) {
      // A block cut by a wall shows the part raised at this step (or the goal's), else its first.
      const int id = blocks.id(r, c);
      const int shown = id == raisedBlock ? raised : id == goal ? goalBlock : id;
      std::snprintf(cell, sizeof cell, "%9.1f", values[shown - 1]);
      out << cell;
    }
    out << "\n\n";
  }
  return out.str();
}

std::string renderStep(const BlockGrid& blocks, const TraceCursor& cursor, int goalBlock) {
  const int centre = cursor.raisedBlock() ? cursor.raisedBlock() : goalBlock;
  return describeStep(blocks, cursor) + "\n\n" +
         renderBlockWindow(blocks, cursor, centre, goalBlock);
}

void runInteractiveStepper(const BlockGrid& blocks, TraceCursor& cursor, int goalBlock,
                           std::istream& in, std::ostream& out) {
  out << "Commands: Enter or n next, p previous, f first, l last, a step number, q quit.\n\n";
  out << renderStep(blocks, cursor, goalBlock) << "> " << std::flush;
  std::string line;
  while (std::getline(in, line)) {
    line.erase(0, line.find_first_not_of(" \t"));
    line.erase(line.find_last_not_of(" \t\r") + 1);
    if (line == "q")
      break;
    if (line.empty() || line == "n") {
      cursor.forward();
    } else if (line == "p") {
      cursor.back();
    } else if (line == "f") {
      cursor.setStep(0);
    } else if (line == "l") {
      cursor.setStep(cursor.stepCount());
    } else if (std::all_of(line.begin(), line.end(),
                           [](char ch) { return ch >= '0' && ch <= '9'; }) &&
               line.size() < 10) {
      cursor.setStep(std::stoi(line));
    } else {
      out << "unknown command '" << line << "'\n> " << std::flush;
      continue;
    }
    out << renderStep(blocks, cursor, goalBlock) << "> " << std::flush;
  }
  out << '\n';
}

}  // namespace bd::cli
