// SPDX-License-Identifier: MIT
// The robot link's notion of time: milliseconds on a monotonic clock, passed into every call.
// Nothing in planner/link reads a real clock, so every timeout and retry is tested with a fake one.
#pragma once

#include <cstdint>

namespace bd::mav {

using Millis = std::int64_t;  // milliseconds on a monotonic clock, any epoch

}  // namespace bd::mav
