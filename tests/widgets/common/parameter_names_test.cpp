// SPDX-License-Identifier: MIT
// Issue #26: every registered planner, each of its parameters and their choices have a name for the
// user (translated like the window's own strings), so none is shown as its bare key.
#include "widgets/common/parameter_names.h"

#include <gtest/gtest.h>

#include "planner/registry/planner_registry.h"

namespace bd {
namespace {

TEST(ParameterNames, EveryPlannerParameterAndChoiceIsNamed) {
  int parameters = 0, choices = 0;
  for (const std::string& name : plannerNames()) {
    EXPECT_TRUE(isListedPlanner(name)) << name;
    auto planner = makePlanner(name);
    ASSERT_NE(planner, nullptr) << name;
    for (const ParameterSpec& spec : planner->parameters()) {
      ++parameters;
      EXPECT_TRUE(isListedParameter(spec.name)) << name << ": " << spec.name;
      for (const std::string& choice : spec.choices) {
        ++choices;
        EXPECT_TRUE(isListedChoice(spec.name, choice)) << spec.name << " = " << choice;
      }
    }
  }
  EXPECT_GT(parameters, 20);
  EXPECT_GT(choices, 8);
  EXPECT_EQ(parameterDisplayName("block"), QStringLiteral("Block size"));
  EXPECT_EQ(choiceDisplayName("optimizer", "gwo"), QStringLiteral("GWO (grey wolves)"));
  EXPECT_EQ(plannerDisplayName("astar"), QStringLiteral("A*"));
  EXPECT_EQ(parameterDisplayName("no-such"), QStringLiteral("no-such"));  // a key is shown as is
}

}  // namespace
}  // namespace bd
