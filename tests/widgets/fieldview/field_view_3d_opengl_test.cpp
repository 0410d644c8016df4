// SPDX-License-Identifier: MIT
// The 3-D view on a real OpenGL platform: ctest runs this under xvfb-run with the xcb platform
// (Mesa's llvmpipe) as FieldView3DOpenGL.RendersASurface; offscreen runs skip it. The rendered
// surface must not be blank: many distinct colours in the plot area, the raw and the filled field
// drawn differently, and the start and goal markers in their colours.
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QGuiApplication>
#include <QImage>
#include <QTest>
#include <QWindow>
#include <set>

#include "tests/widgets/fieldview/fieldview_fixture.h"
#include "widgets/fieldview/animation_export.h"
#include "widgets/fieldview/field_view_3d.h"
#include "widgets/fieldview/fill_explorer.h"
#include "widgets/fieldview/fill_stepper.h"
#include "widgets/marker_style.h"

namespace bd {
namespace {

int distinctColours(const QImage& image) {
  std::set<QRgb> colours;
  for (int y = image.height() / 5; y < image.height() * 4 / 5; y += 2)
    for (int x = image.width() / 5; x < image.width() * 4 / 5; x += 2)
      colours.insert(image.pixel(x, y) & 0xffffff);
  return static_cast<int>(colours.size());
}

int pixelsLike(const QImage& image, QColor colour) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      n += std::abs(c.red() - colour.red()) + std::abs(c.green() - colour.green()) +
               std::abs(c.blue() - colour.blue()) <
           60;
    }
  return n;
}

TEST(FieldView3DOpenGL, RendersASurface) {
  if (QGuiApplication::platformName() != QLatin1String("xcb"))
    GTEST_SKIP() << "runs under xvfb-run with QT_QPA_PLATFORM=xcb (ctest FieldView3D.OpenGL)";
  ASSERT_TRUE(FieldView3D::platformSupports3D()) << "no OpenGL context on xcb";
  FillScene scene = testing::uScene();
  scene.path = {scene.start, {50.5, 20.5}, {80.5, 20.5}, {80.5, 85.5}, scene.goal};
  FieldView3D view;
  view.resize(800, 600);
  view.setScene(scene);
  view.show();
  ASSERT_TRUE(view.hasGraph());
  const QImage raw = view.renderImage(QSize(800, 600));
  ASSERT_FALSE(raw.isNull());
  EXPECT_GT(distinctColours(raw), 300);
  EXPECT_GT(pixelsLike(raw, markers::startColour()), 5);
  EXPECT_GT(pixelsLike(raw, markers::goalColour()), 5);
  view.setField(SurfaceField::Filled);
  const QImage filled = view.renderImage(QSize(800, 600));
  EXPECT_GT(distinctColours(filled), 100);
  EXPECT_NE(raw, filled);
  // The view's grab holds the rendered surface (the filled one, as shown now).
  const QImage grabbed = view.grabView();
  EXPECT_GT(distinctColours(grabbed), 100);
  if (qEnvironmentVariableIsSet("FIELDVIEW_DUMP")) {
    raw.save("/tmp/fv3d_raw.png");
    grabbed.save("/tmp/fv3d_grab.png");
  }
}

// #26: the arrows stopped once the 3-D view had the focus. Its window hands the stepper's keys
// on; and the 3-D tab exports as an animation here (on xcb), one frame per step.
TEST(FieldView3DOpenGL, TheStepperKeysWorkOnTheSurfaceAndItsStepsExport) {
  if (QGuiApplication::platformName() != QLatin1String("xcb"))
    GTEST_SKIP() << "runs under xvfb-run with QT_QPA_PLATFORM=xcb (ctest FieldView3D.OpenGL)";
  FillExplorer explorer;
  explorer.resize(900, 700);
  explorer.setScene(testing::uScene());
  explorer.show();
  ASSERT_TRUE(explorer.showTab(QStringLiteral("field3d")));
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&explorer));
  QWindow* surface = explorer.fieldView3D()->surfaceWindow();
  ASSERT_NE(surface, nullptr);
  surface->requestActivate();
  QTest::qWait(200);
  QTest::keyClick(surface, Qt::Key_Right);
  EXPECT_EQ(explorer.stepper()->step(), 1);
  QTest::keyClick(surface, Qt::Key_End);
  EXPECT_EQ(explorer.stepper()->step(), explorer.stepper()->stepCount());
  QTest::keyClick(surface, Qt::Key_Home);
  EXPECT_EQ(explorer.stepper()->step(), 0);

  AnimationRequest request;
  request.file = QDir::temp().filePath(QStringLiteral("bd-field3d-test.mp4"));
  request.tab = QStringLiteral("field3d");
  request.first = 0;
  request.last = 3;
  const AnimationResult result = exportAnimation(explorer, request);
  EXPECT_TRUE(result.written) << result.problem.toStdString();
  EXPECT_EQ(result.frames, 4);
  QFile::remove(request.file);
}

}  // namespace
}  // namespace bd
