// SPDX-License-Identifier: MIT
// The planners the Compare dock offers: Bulldozer once per optimizer, then every baseline of the
// registry, each with a stable id (the CSV's planner column) and the parameters it plans with.
#pragma once

#include <QString>
#include <string>
#include <vector>

#include "planner/core/parameters.h"

namespace bd {

struct CompareEntry {
  std::string id;           // "bulldozer-gwo", "apf", "rrt-star", ...
  std::string plannerName;  // the registry's name (planner/registry/planner_registry.h)
  std::string optimizer;    // Bulldozer: gwo, pso, ga, abc or exact; empty for the others
  bool tickedByDefault = false;

  friend bool operator==(const CompareEntry&, const CompareEntry&) = default;
};

// In the dock's order: the five Bulldozer optimizers, APF, adaptive APF, fluid, A*, PRM, RRT,
// RRT-Connect, RRT*.
const std::vector<CompareEntry>& compareEntries();
const CompareEntry* findCompareEntry(const std::string& id);

// "Bulldozer (GWO)", "Adaptive APF", "RRT*", ... in the language of the moment.
QString compareEntryLabel(const CompareEntry& entry);

// What `entry` plans with: the document's parameters when the document plans with the same
// planner (the Parameters panel's values; Bulldozer with the entry's optimizer), otherwise the
// planner's defaults with the document's robot (robot-radius, clearance) where the planner takes
// it, so every planner plans for the same robot. The seed is always set (the document's or the
// default), so a comparison repeats exactly.
ParameterSet compareParameters(const CompareEntry& entry, const ParameterSpecs& specs,
                               const std::string& documentPlanner,
                               const ParameterSet& documentParameters);

}  // namespace bd
