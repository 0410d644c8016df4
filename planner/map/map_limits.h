// SPDX-License-Identifier: MIT
// The largest map the product opens or creates: one place to adjust it. Every reader checks the
// dimensions a file's header claims against these limits BEFORE it allocates the pixels (PGM/PNM,
// PNG, BMP and JPEG headers are read first; the Moving AI header; a ROS YAML's image), and so do
// the application's New Map and Resize Map dialogs. Above the limits the answer is a clear
// refusal (bd::InputError naming the file and the size), never an out-of-memory kill.
//
// Chosen so that the planner's per-map state (the field, the blocks, the inflated copy, the
// component labels and the search arrays, a few tens of bytes per pixel; BENCHMARKS.md has the
// measured footprint at 8000 x 8000) fits comfortably on a 24 GB, 2-core machine.
#pragma once

#include <cstdint>
#include <string>

namespace bd {

inline constexpr long long kMaxMapSide = 16384;              // pixels, width or height
inline constexpr long long kMaxMapPixels = 8000LL * 8000LL;  // width x height

// Throws InputError "<what>: ..." for a width or height <= 0 (an empty map), a side above
// kMaxMapSide or more than kMaxMapPixels pixels. `what` names the file (or the dialog).
void checkMapSize(long long width, long long height, const std::string& what);

// The text of the limit, for messages and help: "16384 px a side and 64000000 pixels (8000 x
// 8000)".
std::string mapLimitText();

}  // namespace bd
