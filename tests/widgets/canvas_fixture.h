// SPDX-License-Identifier: MIT
// The widget tests' canvas: a 40 x 30 free map (start bottom left, goal top right) in a document,
// shown in a MapCanvas of about 10 widget px per map px, and mouse helpers in map coordinates.
#pragma once

#include <gtest/gtest.h>

#include <QPoint>
#include <QTest>
#include <memory>

#include "widgets/canvas/map_canvas.h"
#include "widgets/document/map_document.h"
#include "widgets/tools/abstract_tool.h"

namespace bd::test {

class CanvasFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    m_doc.load(OccupancyGrid(40, 30), {1.5, 28.5}, {38.5, 1.5}, "fake", {}, {});
    m_canvas = std::make_unique<MapCanvas>(&m_doc);
    m_canvas->resize(416, 316);
    m_canvas->show();
    m_canvas->fitToWindow();
  }
  void use(AbstractTool& tool) {
    tool.setDocument(&m_doc);
    m_canvas->setTool(&tool);
  }
  QPoint at(double x, double y) const { return m_canvas->mapToWidget({x, y}).toPoint(); }
  void click(double x, double y, Qt::MouseButton b = Qt::LeftButton) {
    QTest::mousePress(m_canvas.get(), b, {}, at(x, y));
    QTest::mouseRelease(m_canvas.get(), b, {}, at(x, y));
  }

  MapDocument m_doc;
  std::unique_ptr<MapCanvas> m_canvas;
};

}  // namespace bd::test
