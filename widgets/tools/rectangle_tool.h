// SPDX-License-Identifier: MIT
// A filled rectangle; Shift makes it a square.
#pragma once

#include "widgets/tools/shape_tool.h"

namespace bd {

class RectangleTool : public ShapeTool {
  Q_OBJECT

 public:
  explicit RectangleTool(QObject* parent = nullptr)
      : ShapeTool(QStringLiteral("rectangle"), QKeySequence(Qt::Key_R), parent) {}
  QString name() const override { return tr("Rectangle"); }

 protected:
  std::vector<Cell> shapeCells(Point2 a, Point2 b, bool constrain) const override;
  PaintTool paintTool() const override { return PaintTool::Rectangle; }
};

}  // namespace bd
