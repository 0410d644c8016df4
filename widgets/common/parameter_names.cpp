// SPDX-License-Identifier: MIT
#include "widgets/common/parameter_names.h"

#include <QCoreApplication>

namespace bd {

namespace {

struct Name {
  const char* key;
  const char* text;  // context "ParameterName"
};

// Every registered planner (ParameterNames.EveryPlannerParameterAndChoiceIsNamed checks).
const Name kPlanners[] = {
    {"bulldozer", QT_TRANSLATE_NOOP("PlannerName", "Bulldozer")},
    {"astar", QT_TRANSLATE_NOOP("PlannerName", "A*")},
    {"fluid", QT_TRANSLATE_NOOP("PlannerName", "Fluid")},
    {"apf", QT_TRANSLATE_NOOP("PlannerName", "APF")},
    {"adaptive-apf", QT_TRANSLATE_NOOP("PlannerName", "Adaptive APF")},
    {"prm", QT_TRANSLATE_NOOP("PlannerName", "PRM")},
    {"rrt", QT_TRANSLATE_NOOP("PlannerName", "RRT")},
    {"rrt-star", QT_TRANSLATE_NOOP("PlannerName", "RRT*")},
    {"rrt-connect", QT_TRANSLATE_NOOP("PlannerName", "RRT-Connect")},
};

// Every parameter of every registered planner (ParameterNames.EveryParameterIsNamed checks).
const Name kParameters[] = {
    {"block", QT_TRANSLATE_NOOP("ParameterName", "Block size")},
    {"fill", QT_TRANSLATE_NOOP("ParameterName", "Fill")},
    {"connectivity", QT_TRANSLATE_NOOP("ParameterName", "Block neighbours")},
    {"optimizer", QT_TRANSLATE_NOOP("ParameterName", "Optimizer")},
    {"population", QT_TRANSLATE_NOOP("ParameterName", "Population")},
    {"iterations", QT_TRANSLATE_NOOP("ParameterName", "Iterations")},
    {"seed", QT_TRANSLATE_NOOP("ParameterName", "Random seed")},
    {"robot-radius", QT_TRANSLATE_NOOP("ParameterName", "Robot radius")},
    {"clearance", QT_TRANSLATE_NOOP("ParameterName", "Clearance")},
    {"shortcuts", QT_TRANSLATE_NOOP("ParameterName", "Shortcuts")},
    {"taut", QT_TRANSLATE_NOOP("ParameterName", "Taut path")},
    {"corridor", QT_TRANSLATE_NOOP("ParameterName", "Corridor check")},
    {"reroute", QT_TRANSLATE_NOOP("ParameterName", "Re-route in clutter")},
    {"stages", QT_TRANSLATE_NOOP("ParameterName", "Stages")},
    {"fallback", QT_TRANSLATE_NOOP("ParameterName", "Dijkstra fallback")},
    {"detour-margin", QT_TRANSLATE_NOOP("ParameterName", "Detour margin")},
    {"attraction", QT_TRANSLATE_NOOP("ParameterName", "Attraction")},
    {"repulsion", QT_TRANSLATE_NOOP("ParameterName", "Repulsion")},
    {"sigma", QT_TRANSLATE_NOOP("ParameterName", "Obstacle width (sigma)")},
    {"step", QT_TRANSLATE_NOOP("ParameterName", "Step length")},
    {"max-steps", QT_TRANSLATE_NOOP("ParameterName", "Most steps")},
    {"window", QT_TRANSLATE_NOOP("ParameterName", "Window")},
    {"adapt", QT_TRANSLATE_NOOP("ParameterName", "Adapt")},
    {"max-adaptations", QT_TRANSLATE_NOOP("ParameterName", "Most adaptations")},
    {"tolerance", QT_TRANSLATE_NOOP("ParameterName", "Tolerance")},
    {"omega", QT_TRANSLATE_NOOP("ParameterName", "Relaxation (omega)")},
    {"samples", QT_TRANSLATE_NOOP("ParameterName", "Samples")},
    {"optimise-time", QT_TRANSLATE_NOOP("ParameterName", "Optimisation time")},
    {"range", QT_TRANSLATE_NOOP("ParameterName", "Range")},
    {"goal-bias", QT_TRANSLATE_NOOP("ParameterName", "Goal bias")},
    {"max-samples", QT_TRANSLATE_NOOP("ParameterName", "Most samples")},
    {"simplify", QT_TRANSLATE_NOOP("ParameterName", "Simplify")},
    {"resolution", QT_TRANSLATE_NOOP("ParameterName", "Grid resolution")},
};

struct Choice {
  const char* parameter;
  const char* value;
  const char* text;  // context "ParameterChoice"
};

// Every choice of every Choice parameter (ParameterNames.EveryChoiceIsNamed checks).
const Choice kChoices[] = {
    {"fill", "paper", QT_TRANSLATE_NOOP("ParameterChoice", "Paper's ramp")},
    {"fill", "flood", QT_TRANSLATE_NOOP("ParameterChoice", "Priority-Flood")},
    {"fill", "literal", QT_TRANSLATE_NOOP("ParameterChoice", "Literal ramp")},
    {"connectivity", "free", QT_TRANSLATE_NOOP("ParameterChoice", "Free space")},
    {"connectivity", "geometric", QT_TRANSLATE_NOOP("ParameterChoice", "Geometric (8 neighbours)")},
    {"optimizer", "gwo", QT_TRANSLATE_NOOP("ParameterChoice", "GWO (grey wolves)")},
    {"optimizer", "pso", QT_TRANSLATE_NOOP("ParameterChoice", "PSO (particle swarm)")},
    {"optimizer", "ga", QT_TRANSLATE_NOOP("ParameterChoice", "GA (genetic algorithm)")},
    {"optimizer", "abc", QT_TRANSLATE_NOOP("ParameterChoice", "ABC (bee colony)")},
    {"optimizer", "exact", QT_TRANSLATE_NOOP("ParameterChoice", "Exact (every pixel)")},
    {"stages", "full", QT_TRANSLATE_NOOP("ParameterChoice", "Full")},
    {"stages", "paper", QT_TRANSLATE_NOOP("ParameterChoice", "The paper's only")},
};

template <std::size_t N>
const Name* findName(const Name (&names)[N], const std::string& key) {
  for (const Name& n : names)
    if (key == n.key)
      return &n;
  return nullptr;
}

const Choice* findChoice(const std::string& parameter, const std::string& value) {
  for (const Choice& c : kChoices)
    if (parameter == c.parameter && value == c.value)
      return &c;
  return nullptr;
}

}  // namespace

QString plannerDisplayName(const std::string& planner) {
  const Name* n = findName(kPlanners, planner);
  return n ? QCoreApplication::translate("PlannerName", n->text) : QString::fromStdString(planner);
}

bool isListedPlanner(const std::string& planner) {
  return findName(kPlanners, planner) != nullptr;
}

QString parameterDisplayName(const std::string& key) {
  const Name* n = findName(kParameters, key);
  return n ? QCoreApplication::translate("ParameterName", n->text) : QString::fromStdString(key);
}

QString choiceDisplayName(const std::string& parameter, const std::string& value) {
  const Choice* c = findChoice(parameter, value);
  return c ? QCoreApplication::translate("ParameterChoice", c->text)
           : QString::fromStdString(value);
}

bool isListedParameter(const std::string& key) {
  return findName(kParameters, key) != nullptr;
}

bool isListedChoice(const std::string& parameter, const std::string& value) {
  return findChoice(parameter, value) != nullptr;
}

}  // namespace bd
