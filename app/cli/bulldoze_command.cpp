// SPDX-License-Identifier: MIT
// `bulldozer bulldoze`: potential field, blocks and backfill on one map, written as a steppable
// trace (JSON) and as the block grids before and after (CSV, the data behind the paper's
// block-average figure).
#include <QCommandLineParser>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "app/cli/cli_common.h"
#include "app/cli/commands.h"
#include "app/cli/trace_view.h"
#include "planner/blocks/block_grid.h"
#include "planner/core/input_error.h"
#include "planner/field/potential_field.h"
#include "planner/bulldozer/bulldoze.h"
#include "planner/fill/fill.h"
#include "planner/fill/trace_cursor.h"
#include "planner/registry/parameter_checks.h"

namespace bd::cli {
namespace {

std::string blocksCsv(const BlockGrid& b, const std::vector<double>& values, const char* what) {
  std::ostringstream out;
  out << "# Bulldozer block values " << what << ": " << b.rows() << " rows x " << b.cols()
      << " cols, block size " << b.blockSize()
      << " px, ids row-major from 1; '*' marks an impassable block (no free cell)\n";
  char buf[64];
  for (int r = 0; r < b.rows(); ++r) {
    for (int c = 0; c < b.cols(); ++c) {
      const int id = b.id(r, c);
      std::snprintf(buf, sizeof buf, "%.4f%s", values[id - 1], b.passable(id) ? "" : "*");
      out << (c ? "," : "") << buf;
    }
    out << '\n';
  }
  // A block cut by a wall has further parts (graph nodes after the row-major ids); the grid shows
  // its first part, these lines the others.
  for (int node = b.count() + 1; node <= b.nodeCount(); ++node) {
    std::snprintf(buf, sizeof buf, "%.4f", values[node - 1]);
    out << "# node " << node << ": another part of block " << b.blockOf(node) << ", value " << buf
        << '\n';
  }
  return out.str();
}

nlohmann::ordered_json traceJson(const BlockGrid& b, const FillResult& r) {
  nlohmann::ordered_json events = nlohmann::ordered_json::array();
  for (const FillEvent& e : r.trace) {
    nlohmann::ordered_json n = nlohmann::ordered_json::object();
    for (const auto& [id, v] : e.neighbours)
      n[std::to_string(id)] = v;
    events.push_back({{"k", e.k},
                      {"block", b.blockOf(e.block)},
                      {"node", e.block},
                      {"before", e.before},
                      {"after", e.after},
                      {"neighbours", n}});
  }
  return events;
}

QString choice(const QCommandLineParser& p, const char* option, const QStringList& allowed) {
  const QString v = p.value(option);
  if (!allowed.contains(v))
    throw InputError(
        QString("--%1: '%2' is not one of %3").arg(option, v, allowed.join(", ")).toStdString());
  return v;
}

std::string joinIds(const std::vector<int>& ids, std::size_t limit = 12) {
  std::string s;
  for (std::size_t i = 0; i < ids.size() && i < limit; ++i)
    s += (i ? ", " : "") + std::to_string(ids[i]);
  if (ids.size() > limit)
    s += ", ...";
  return s;
}

}  // namespace

int runBulldoze(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Computes the potential field of a map, cuts it into blocks and backfills every "
      "local-minimum block (the Bulldozer technique), writing the iterations as a JSON trace.");
  parser.addHelpOption();
  parser.addOptions({
      {"map", "Map file (ROS YAML, scenario, image, Moving AI .map).", "FILE"},
      {"goal", "Goal X,Y in pixels (origin top-left, y down); default: the map's.", "X,Y"},
      {"block", "Block size s in pixels (default 10).", "N", "10"},
      {"fill",
       "Fill strategy: paper (the paper's ramp, terminating), flood (Priority-Flood) or literal "
       "(the published ramp taken literally: 1000, 997.5, 996.0, ...; stops where it cycles).",
       "paper|flood|literal", "paper"},
      {"connectivity",
       "Block neighbours: free (a free path joins them) or geometric (the paper's 8).",
       "geometric|free", "free"},
      {"ramp-top", "The ramp top V1 (default: derived from the field).", "V", "0"},
      {"epsilon", "Priority-Flood's minimal rise per block (default 0.001).", "E", "0.001"},
      {"world", "Read --goal in metres in the map's frame."},
      {"trace", "Write the iteration trace (JSON) here.", "FILE"},
      {"blocks-before", "Write the block values before filling (CSV) here.", "FILE"},
      {"blocks-after", "Write the block values after filling (CSV) here.", "FILE"},
      {"step", "Print the block values around the block raised at step K (0: before the fill).",
       "K"},
      {"interactive",
       "Step forward and backward through the trace: commands read from standard input."},
  });
  if (!parser.parse(arguments))
    throw InputError(parser.errorText().toStdString());
  if (parser.isSet("help")) {
    printCommandHelp(parser, "bulldozer bulldoze --map FILE --trace FILE [options]");
    return kOk;
  }
  if (!parser.positionalArguments().isEmpty())
    throw InputError("unexpected argument '" + parser.positionalArguments().first().toStdString() +
                     "'");
  if (!parser.isSet("map"))
    throw InputError("--map is required (see --help)");
  if (!parser.isSet("trace"))
    throw InputError("--trace is required (see --help)");

  bool ok = false;
  const int blockSize = parser.value("block").toInt(&ok);
  if (!ok || blockSize < 1)
    throw InputError("--block: '" + parser.value("block").toStdString() +
                     "' is not a whole number of pixels >= 1");
  const FillStrategy strategy =
      fillStrategyNamed(choice(parser, "fill", {"paper", "flood", "literal"}).toStdString());
  const bool flood = strategy == FillStrategy::PriorityFlood;
  const bool free = choice(parser, "connectivity", {"geometric", "free"}) == "free";
  const FieldParameters fieldParams;
  FillOptions fillOptions = fillOptionsFor(strategy, fieldParams);
  fillOptions.rampTop = parser.value("ramp-top").toDouble(&ok);
  if (!ok)
    throw InputError("--ramp-top: '" + parser.value("ramp-top").toStdString() +
                     "' is not a number");
  fillOptions.epsilon = parser.value("epsilon").toDouble(&ok);
  if (!ok || !(fillOptions.epsilon > 0.0))
    throw InputError("--epsilon: '" + parser.value("epsilon").toStdString() +
                     "' is not a number > 0");

  int step = -1;
  if (parser.isSet("step")) {
    step = parser.value("step").toInt(&ok);
    if (!ok || step < 0)
      throw InputError("--step: '" + parser.value("step").toStdString() +
                       "' is not a whole number >= 0");
  }

  const LoadedMap map = loadMapForCli(parser.value("map"));
  const Point2 goal =
      resolvePoint(map, parser.value("goal"), "--goal", map.goal, parser.isSet("world"));
  const OccupancyGrid& grid = map.grid;  // (resolvePoint refused a goal in an obstacle)
  if (auto problem = checkBlockSize(blockSize, grid))
    throw InputError("--" + *problem);

  const Result run =
      bulldoze(grid, goal, blockSize, free ? Connectivity::Free : Connectivity::Geometric,
               fillOptions, fieldParams);
  const BlockGrid& blocks = run.artifacts->blocks;
  const int goalBlock = run.artifacts->goalBlock;
  const FillResult& result = run.artifacts->fill;
  const double fieldMs = run.phaseMs("field"), blocksMs = run.phaseMs("blocks"),
               fillMs = run.phaseMs("fill");

  int passable = 0;
  for (int id = 1; id <= blocks.count(); ++id)
    passable += blocks.passable(id) ? 1 : 0;
  std::vector<int> partBlocks;
  for (int node = blocks.count() + 1; node <= blocks.nodeCount(); ++node)
    partBlocks.push_back(blocks.blockOf(node));

  nlohmann::ordered_json j;
  j["map"] = map.path;
  j["goal"] = {{"x", goal.x}, {"y", goal.y}};
  j["fill"] = nameOf(strategy);
  j["connectivity"] = free ? "free" : "geometric";
  j["ramp_top"] = result.rampTop;
  j["field"] = {{"a", fieldParams.attraction},
                {"b", fieldParams.repulsion},
                {"sigma_x", fieldParams.sigmaX},
                {"sigma_y", fieldParams.sigmaY}};
  j["blocks"] = {{"rows", blocks.rows()},      {"cols", blocks.cols()},
                 {"size", blocks.blockSize()}, {"goal", blocks.blockOf(goalBlock)},
                 {"goal_node", goalBlock},     {"passable", passable}};
  j["initial_minima"] = result.initialMinima;
  nlohmann::ordered_json parts = nlohmann::ordered_json::array();
  for (int node = blocks.count() + 1; node <= blocks.nodeCount(); ++node)
    parts.push_back({{"node", node}, {"block", blocks.blockOf(node)}});
  j["blocks"]["nodes"] = blocks.nodeCount();
  j["blocks"]["parts"] = parts;
  j["iterations"] = traceJson(blocks, result);
  j["unreachable"] = result.unreachable;
  if (result.cycle)
    j["cycle"] = {{"block", blocks.blockOf(result.cycle->block)},
                  {"node", result.cycle->block},
                  {"iteration", result.cycle->iteration},
                  {"raised_at", result.cycle->raisedAt},
                  {"value", result.cycle->value}};
  j["time_ms"] = {{"field", fieldMs}, {"blocks", blocksMs}, {"fill", fillMs}};

  const std::string tracePath = parser.value("trace").toStdString();
  writeTextFileAtomically(tracePath, j.dump(1) + "\n");
  if (parser.isSet("blocks-before"))
    writeTextFileAtomically(parser.value("blocks-before").toStdString(),
                            blocksCsv(blocks, blocks.values(), "before filling"));
  if (parser.isSet("blocks-after"))
    writeTextFileAtomically(parser.value("blocks-after").toStdString(),
                            blocksCsv(blocks, result.values, "after filling"));

  std::printf("map          %s (%d x %d px, %g m/px)\n", map.path.c_str(), grid.width(),
              grid.height(), grid.resolution());
  std::printf("goal         (%g, %g) px, block %d\n", goal.x, goal.y, blocks.blockOf(goalBlock));
  std::printf("blocks       %d x %d of %d px, %d passable, connectivity %s\n", blocks.rows(),
              blocks.cols(), blocks.blockSize(), passable, free ? "free" : "geometric");
  if (blocks.nodeCount() > blocks.count())
    std::printf("parts        %d blocks cut by walls: %d graph nodes in all\n",
                int(std::set<int>(partBlocks.begin(), partBlocks.end()).size()),
                blocks.nodeCount());
  std::printf("minima       %zu before filling%s%s\n", result.initialMinima.size(),
              result.initialMinima.empty() ? "" : ": ", joinIds(result.initialMinima).c_str());
  if (flood)
    std::printf("fill         priority-flood, %zu iterations\n", result.trace.size());
  else
    std::printf("fill         %s ramp, %zu iterations, ramp top %.1f%s\n",
                strategy == FillStrategy::LiteralRamp ? "literal paper" : "paper",
                result.trace.size(),
                result.rampTop,
                result.trace.empty() ? ""
                                     : (", first raised block " +
                                        std::to_string(blocks.blockOf(result.trace.front().block)))
                                           .c_str());
  std::printf("unreachable  %zu blocks%s%s\n", result.unreachable.size(),
              result.unreachable.empty() ? "" : ": ", joinIds(result.unreachable).c_str());
  std::printf("time         field %.2f ms, blocks %.2f ms, fill %.2f ms\n", fieldMs, blocksMs,
              fillMs);
  std::printf("trace        %s\n", tracePath.c_str());
  if (const auto& c = result.cycle)
    std::printf("cycle        at iteration %d block %d, raised at iteration %d to %.4g, is a local "
                "minimum again: the rule would raise it for ever\n",
                c->iteration, blocks.blockOf(c->block), c->raisedAt, c->value);

  if (step >= 0 || parser.isSet("interactive")) {
    TraceCursor cursor(blocks.values(), result.trace);
    if (step > cursor.stepCount())
      throw InputError("--step: " + std::to_string(step) + " is past the last step " +
                       std::to_string(cursor.stepCount()));
    cursor.setStep(std::max(step, 0));
    std::fflush(stdout);
    if (parser.isSet("interactive"))
      runInteractiveStepper(blocks, cursor, goalBlock, std::cin, std::cout);
    else
      std::cout << '\n' << renderStep(blocks, cursor, goalBlock) << std::flush;
  }

  if (const auto& c = result.cycle) {
    std::fflush(stdout);
    std::fprintf(stderr,
                 "bulldozer bulldoze: the literal ramp cycles at iteration %d on block %d (raised "
                 "at iteration %d); the trace stops there\n",
                 c->iteration, blocks.blockOf(c->block), c->raisedAt);
    return kPlannerFailed;
  }
  return kOk;
}

}  // namespace bd::cli
