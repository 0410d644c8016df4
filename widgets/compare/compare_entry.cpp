// SPDX-License-Identifier: MIT
#include "widgets/compare/compare_entry.h"

#include <QCoreApplication>

#include "widgets/common/parameter_names.h"

namespace bd {

namespace {

// The translators' context of this file's texts (lupdate reads the macro's argument; a tr() of a
// free function would file them under the namespace).
struct Text {
  Q_DECLARE_TR_FUNCTIONS(CompareEntry)
};

}  // namespace

const std::vector<CompareEntry>& compareEntries() {
  static const std::vector<CompareEntry> entries = {
      {"bulldozer-gwo", "bulldozer", "gwo", true},
      {"bulldozer-pso", "bulldozer", "pso", false},
      {"bulldozer-ga", "bulldozer", "ga", false},
      {"bulldozer-abc", "bulldozer", "abc", false},
      {"bulldozer-exact", "bulldozer", "exact", false},
      {"apf", "apf", {}, true},
      {"adaptive-apf", "adaptive-apf", {}, true},
      {"fluid", "fluid", {}, true},
      {"astar", "astar", {}, true},
      {"prm", "prm", {}, true},
      {"rrt", "rrt", {}, false},
      {"rrt-connect", "rrt-connect", {}, true},
      {"rrt-star", "rrt-star", {}, false},
  };
  return entries;
}

const CompareEntry* findCompareEntry(const std::string& id) {
  for (const CompareEntry& entry : compareEntries())
    if (entry.id == id)
      return &entry;
  return nullptr;
}

QString compareEntryLabel(const CompareEntry& entry) {
  if (entry.plannerName == "bulldozer") {
    if (entry.optimizer == "exact")
      return Text::tr("Bulldozer (exact)");
    return Text::tr("Bulldozer (%1)").arg(QString::fromStdString(entry.optimizer).toUpper());
  }
  return plannerDisplayName(entry.plannerName);
}

ParameterSet compareParameters(const CompareEntry& entry, const ParameterSpecs& specs,
                               const std::string& documentPlanner,
                               const ParameterSet& documentParameters) {
  ParameterSet set;
  if (entry.plannerName == documentPlanner) {
    set = documentParameters;
  } else {
    for (const char* shared : {"robot-radius", "clearance"})
      if (findSpec(specs, shared))
        if (auto value = documentParameters.raw(shared))
          set.set(shared, *value);
  }
  if (!entry.optimizer.empty() && findSpec(specs, "optimizer"))
    set.set("optimizer", entry.optimizer);
  if (const ParameterSpec* seed = findSpec(specs, "seed"); seed && !set.has("seed"))
    set.set("seed", seed->defaultValue);
  return set;
}

}  // namespace bd
