// SPDX-License-Identifier: MIT
// A filled ellipse; Shift makes it a circle.
#pragma once

#include "widgets/tools/shape_tool.h"

namespace bd {

class EllipseTool : public ShapeTool {
  Q_OBJECT

 public:
  explicit EllipseTool(QObject* parent = nullptr)
      : ShapeTool(QStringLiteral("ellipse"), QKeySequence(Qt::Key_O), parent) {}
  QString name() const override { return tr("Ellipse"); }

 protected:
  std::vector<Cell> shapeCells(Point2 a, Point2 b, bool constrain) const override;
  PaintTool paintTool() const override { return PaintTool::Ellipse; }
};

}  // namespace bd
