// SPDX-License-Identifier: MIT
#include "planner/core/robot_footprint.h"

#include <charconv>
#include <cmath>
#include <string>

#include "planner/core/input_error.h"

namespace bd {
namespace {

double metres(const ParameterSet& set, const std::string& name) {
  const std::optional<std::string> text = set.raw(name);
  if (!text)
    return 0.0;
  double v = 0.0;
  const char* end = text->data() + text->size();
  const auto [ptr, ec] = std::from_chars(text->data(), end, v);
  if (ec != std::errc() || ptr != end || !std::isfinite(v))
    throw InputError(name + ": '" + *text + "' is not a number");
  return v;
}

}  // namespace

RobotFootprint robotFootprint(const ParameterSet& set) {
  return {metres(set, "robot-radius"), metres(set, "clearance")};
}

}  // namespace bd
