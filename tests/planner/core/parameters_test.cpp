// SPDX-License-Identifier: MIT
#include "planner/core/parameters.h"

#include <gtest/gtest.h>

#include "planner/core/input_error.h"

namespace bd {
namespace {

ParameterSpecs specs() {
  using T = ParameterSpec::Type;
  return {
      {"block", T::Int, 2, 100, "10", {}, "block size in pixels"},
      {"step", T::Double, 0.1, 5, "1.5", {}, "step"},
      {"fill", T::Choice, 0, 0, "paper", {"paper", "flood"}, "fill strategy"},
      {"shortcuts", T::Bool, 0, 0, "true", {}, "shortcuts"},
  };
}

TEST(Parameters, DefaultsApplyWhenUnset) {
  ParameterSet set;
  EXPECT_EQ(getInt(specs(), set, "block"), 10);
  EXPECT_DOUBLE_EQ(getDouble(specs(), set, "step"), 1.5);
  EXPECT_EQ(getChoice(specs(), set, "fill"), "paper");
  EXPECT_TRUE(getBool(specs(), set, "shortcuts"));
}

TEST(Parameters, ValidateNamesTheProblem) {
  EXPECT_EQ(validate(specs(), ParameterSet({{"block", "1"}})), "block: 1 is below the minimum 2");
  EXPECT_EQ(validate(specs(), ParameterSet({{"block", "2.5"}})),
            "block: '2.5' is not a whole number");
  EXPECT_EQ(validate(specs(), ParameterSet({{"fill", "x"}})), "fill: 'x' is not one of paper|flood");
  EXPECT_EQ(validate(specs(), ParameterSet({{"nope", "1"}})), "unknown parameter 'nope'");
  EXPECT_EQ(validate(specs(), ParameterSet({{"step", "abc"}})), "step: 'abc' is not a number");
  EXPECT_FALSE(validate(specs(), ParameterSet({{"block", "20"}, {"fill", "flood"}})).has_value());
}

TEST(Parameters, TypedReadRejectsBadValue) {
  EXPECT_THROW(getInt(specs(), ParameterSet({{"block", "500"}}), "block"), InputError);
  EXPECT_THROW(getDouble(specs(), ParameterSet(), "missing"), InputError);
}

}  // namespace
}  // namespace bd
