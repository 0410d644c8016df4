// SPDX-License-Identifier: MIT
#include "widgets/fieldview/field_view_3d.h"

#include <gtest/gtest.h>

#include <QGuiApplication>
#include <QLabel>

#include "tests/widgets/fieldview/fieldview_fixture.h"

namespace bd {
namespace {

TEST(FieldView3D, OffscreenShowsALabelInsteadOfCrashing) {
  if (QGuiApplication::platformName() != QLatin1String("offscreen")) {
    GTEST_SKIP() << "runs on the offscreen platform";
  }
  FieldView3D view;
  view.setScene(testing::uScene());
  view.show();
  EXPECT_FALSE(FieldView3D::platformSupports3D());
  EXPECT_FALSE(view.hasGraph());
  EXPECT_FALSE(view.ensureGraph());
  EXPECT_TRUE(view.renderImage(QSize(200, 200)).isNull());
  auto* label = view.findChild<QLabel*>(QStringLiteral("placeholder"));
  ASSERT_NE(label, nullptr);
  EXPECT_TRUE(label->text().contains(QStringLiteral("offscreen")));
}

TEST(FieldView3D, DownsamplesLargeFields) {
  FillScene scene = testing::uScene();
  FieldView3D view;
  view.setScene(scene);
  EXPECT_EQ(view.sampleCols(), 100);
  EXPECT_EQ(view.sampleRows(), 100);
  scene.field = Grid2D<double>(1000, 500, 1.0);
  scene.blocks = makeBlockLayout(1000, 500, 10);
  view.setScene(scene);
  EXPECT_LE(view.sampleCols(), 160);
  EXPECT_GE(view.sampleCols(), 100);
  // The aspect ratio survives (one sample per stride, the last one partial).
  EXPECT_NEAR(view.sampleRows(), view.sampleCols() / 2.0, 1.0);
}

}  // namespace
}  // namespace bd
