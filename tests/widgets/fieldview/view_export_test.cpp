// SPDX-License-Identifier: MIT
// Every field view exports as PNG, SVG and PDF (read back: PNG by QImage, SVG by QSvgRenderer, PDF
// by its header, trailer and page object), and a failing export leaves the old file as it was.
#include <gtest/gtest.h>

#include <QFile>
#include <QImage>
#include <QSvgRenderer>
#include <QTemporaryDir>

#include "tests/widgets/fieldview/fieldview_fixture.h"
#include "widgets/fieldview/block_view.h"
#include "widgets/fieldview/field_view_2d.h"
#include "widgets/fieldview/field_view_3d.h"
#include "widgets/fieldview/fill_explorer.h"

namespace bd {
namespace {

QByteArray readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

void expectValidFigures(const std::function<QString(const QString&)>& exporter,
                        const QString& dir) {
  const QString png = dir + "/view.png", svg = dir + "/view.svg", pdf = dir + "/view.pdf";
  ASSERT_EQ(exporter(png), QString());
  ASSERT_EQ(exporter(svg), QString());
  ASSERT_EQ(exporter(pdf), QString());
  const QByteArray pngBytes = readAll(png);
  EXPECT_TRUE(pngBytes.startsWith("\x89PNG\r\n\x1a\n"));
  const QImage image(png);
  ASSERT_FALSE(image.isNull());
  EXPECT_GE(image.width(), 100);
  QSvgRenderer renderer(svg);
  EXPECT_TRUE(renderer.isValid());
  EXPECT_GT(renderer.defaultSize().width(), 50);
  const QByteArray pdfBytes = readAll(pdf);
  EXPECT_TRUE(pdfBytes.startsWith("%PDF-"));
  EXPECT_TRUE(pdfBytes.trimmed().endsWith("%%EOF"));
  EXPECT_TRUE(pdfBytes.contains("/Type /Page") || pdfBytes.contains("/Type/Page"));
}

TEST(ViewExport, BlockViewWritesPngSvgAndPdf) {
  QTemporaryDir dir;
  BlockView view;
  const FillScene scene = testing::uScene();
  view.setBlockLayout(scene.blocks);
  view.setValues(scene.fill.values);
  expectValidFigures([&](const QString& f) { return view.exportFigure(f); }, dir.path());
  // The SVG keeps the block ids as text (vectors, not one raster image).
  EXPECT_TRUE(readAll(dir.path() + "/view.svg").contains(">85<"));
}

TEST(ViewExport, FieldView2DWritesPngSvgAndPdf) {
  QTemporaryDir dir;
  FieldView2D view;
  view.setScene(testing::uScene());
  expectValidFigures([&](const QString& f) { return view.exportFigure(f); }, dir.path());
  // The axes are vector text in the SVG.
  EXPECT_TRUE(readAll(dir.path() + "/view.svg").contains("x (px)"));
}

TEST(ViewExport, AFailingExportLeavesTheOldFile) {
  QTemporaryDir dir;
  const QString old = dir.filePath("old.png");
  {
    QFile f(old);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("the old figure");
  }
  FieldView2D flat;
  flat.setScene(testing::uScene());
  // An unknown format and an unwritable place fail with a message; nothing changes.
  EXPECT_FALSE(flat.exportFigure(dir.filePath("old.xyz")).isEmpty());
  EXPECT_FALSE(flat.exportFigure(dir.filePath("missing/dir/view.png")).isEmpty());
  EXPECT_EQ(readAll(old), QByteArray("the old figure"));
  if (!FieldView3D::platformSupports3D()) {
    // Without OpenGL the 3-D view has nothing to export: it says so and keeps the old file.
    FieldView3D surface;
    surface.setScene(testing::uScene());
    const QString problem = surface.exportFigure(old);
    EXPECT_TRUE(problem.contains(QStringLiteral("OpenGL"))) << problem.toStdString();
    EXPECT_EQ(readAll(old), QByteArray("the old figure"));
  }
}

TEST(ViewExport, TheExplorerExportsItsCurrentTab) {
  QTemporaryDir dir;
  FillExplorer explorer;
  explorer.setScene(testing::uScene());
  ASSERT_TRUE(explorer.showTab(QStringLiteral("field2d")));
  EXPECT_EQ(explorer.currentViewName(), QStringLiteral("field2d"));
  const QString svg = dir.filePath("current.svg");
  ASSERT_EQ(explorer.exportCurrentView(svg), QString());
  EXPECT_TRUE(readAll(svg).contains("potential"));  // the 2-D view's colour scale title
  ASSERT_TRUE(explorer.showTab(QStringLiteral("blocks")));
  ASSERT_EQ(explorer.exportCurrentView(svg), QString());
  EXPECT_TRUE(readAll(svg).contains("local minimum"));  // the block view's legend
  EXPECT_FALSE(explorer.showTab(QStringLiteral("nonsense")));
}

}  // namespace
}  // namespace bd
