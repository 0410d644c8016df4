// SPDX-License-Identifier: MIT
// The one planner interface every technique in the product implements (Bulldozer and the
// baselines): a Problem in, a Result out, a StopCondition checked inside every loop.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/core/geometry.h"
#include "planner/core/occupancy_grid.h"
#include "planner/core/parameters.h"
#include "planner/core/stop_condition.h"

namespace bd {

struct BulldozerArtifacts;  // planner/bulldozer/artifacts.h

enum class PlanStatus {
  Success,       // path from start to goal, collision-free
  NoPath,        // start and goal are not connected
  StartInvalid,  // start outside the map or in an obstacle
  GoalInvalid,   // goal outside the map or in an obstacle
  LocalMinimum,  // a potential-field method got trapped (Result::trap says where)
  TooNarrow,     // joined by free space, but too narrow for the robot (Result::narrowest: where)
  Timeout,       // the stop condition's deadline passed
  Cancelled,     // the stop condition was cancelled
  InvalidParameters,
};

const char* toString(PlanStatus status);  // "Success", "NoPath", ...

// Where the map is too narrow for the robot (paths/narrow_passage.h finds it).
struct NarrowPassage {
  Point2 where;          // pixel units: the middle of the tightest spot
  double widthPx = 0.0;  // twice its clearance: the widest disc that passes has this diameter
};

struct Problem {
  // Shared and immutable: planners may cache work per map (the repulsive field depends only on the
  // map), keyed on this pointer, so a new goal does not recompute it.
  std::shared_ptr<const OccupancyGrid> map;
  Point2 start;
  Point2 goal;
  ParameterSet parameters;
  // Ask the planner to record how it built the path (Bulldozer: Result::artifacts->construction,
  // for teaching). The path is the same either way.
  bool record = false;
};

struct PhaseTiming {
  std::string phase;  // "field", "blocks", "fill", "descent", "optimisation", "detours", ...
  double ms = 0.0;
};

// What a path is made of, for drawing: the GUI colours detours apart from straight segments.
enum class SegmentKind { Straight, Detour };

struct Result {
  PlanStatus status = PlanStatus::NoPath;
  std::string message;  // why, in one sentence, for the status bar and stderr
  Path path;            // starts exactly at start, ends exactly at goal on Success
  // segmentKinds[i] describes path[i] -> path[i + 1]; empty when the planner does not say.
  std::vector<SegmentKind> segmentKinds;
  std::vector<Point2> keyPoints;           // e.g. the point chosen inside each block
  std::optional<Point2> trap;              // LocalMinimum: where the method got stuck
  std::optional<NarrowPassage> narrowest;  // TooNarrow: the tightest spot on the widest way
  std::vector<PhaseTiming> timings;
  // Cancelled / Timeout: the phase that saw the stop ("fill", ...); empty when the planner does
  // not say.
  std::string stoppedIn;
  double totalMs = 0.0;
  std::map<std::string, double> diagnostics;  // e.g. "fill_iterations", "expanded_nodes"
  // What the planner built on the way, for the views and the command line: Bulldozer's field,
  // blocks, fill, descent and construction record (planner/bulldozer/artifacts.h); null for the
  // other planners, and when the run ended before the field was built.
  std::shared_ptr<const BulldozerArtifacts> artifacts;

  bool ok() const { return status == PlanStatus::Success; }
  // The time of phase `phase` (timings), 0 when the planner has no such phase.
  double phaseMs(const std::string& phase) const;
};

class Planner {
 public:
  virtual ~Planner() = default;

  virtual std::string name() const = 0;         // "bulldozer", "astar", ...
  virtual std::string description() const = 0;  // two lines: what it does, which paper
  virtual ParameterSpecs parameters() const = 0;

  // Not thread-safe on one instance (planners cache); use one instance per thread.
  virtual Result solve(const Problem& problem, const StopCondition& stop) = 0;
};

}  // namespace bd
