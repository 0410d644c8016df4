// SPDX-License-Identifier: MIT
#include "planner/map/map_limits.h"

#include "planner/core/input_error.h"

namespace bd {

std::string mapLimitText() {
  return std::to_string(kMaxMapSide) + " px a side and " + std::to_string(kMaxMapPixels) +
         " pixels in all";
}

void checkMapSize(long long width, long long height, const std::string& what) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (width <= 0 || height <= 0)
    throw InputError(what + ": the map is " + size + " pixels (empty)");
  if (width > kMaxMapSide || height > kMaxMapSide || width * height > kMaxMapPixels) {
    throw InputError(what + ": a " + size + " map is larger than the limit of " + mapLimitText() +
                     " (planner/map/map_limits.h)");
  }
}

}  // namespace bd
