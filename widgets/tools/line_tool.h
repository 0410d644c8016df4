// SPDX-License-Identifier: MIT
// A straight wall as wide as the brush.
#pragma once

#include "widgets/tools/shape_tool.h"

namespace bd {

class LineTool : public ShapeTool {
  Q_OBJECT

 public:
  explicit LineTool(QObject* parent = nullptr)
      : ShapeTool(QStringLiteral("line"), QKeySequence(Qt::Key_L), parent) {}
  QString name() const override { return tr("Line"); }

 protected:
  std::vector<Cell> shapeCells(Point2 a, Point2 b, bool constrain) const override;
  PaintTool paintTool() const override { return PaintTool::Line; }
};

}  // namespace bd
