// SPDX-License-Identifier: MIT
// The tool an edit of cells was made with: it names the edit in the History ("Rectangle").
#pragma once

namespace bd {

enum class PaintTool { Brush, Eraser, Line, Rectangle, Ellipse, Polygon, BucketFill };

}  // namespace bd
