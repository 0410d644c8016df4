// SPDX-License-Identifier: MIT
#include "widgets/export/figure_export.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QImage>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>
#include <QSvgGenerator>
#include <QWidget>

namespace bd {

namespace {

// The translators' context of this file's texts (lupdate reads the macro's argument; a tr() of a
// free function would file them under the namespace).
struct Text {
  Q_DECLARE_TR_FUNCTIONS(FigureExport)
};

QString writePng(const FigurePainter& paint, QSize size, QSaveFile& out) {
  QImage image(size, QImage::Format_ARGB32_Premultiplied);
  image.fill(Qt::white);
  {
    QPainter painter(&image);
    paint(painter, QRectF(QPointF(0, 0), QSizeF(size)));
  }
  if (!image.save(&out, "PNG"))
    return Text::tr("could not encode the PNG image");
  return {};
}

void writeSvg(const FigurePainter& paint, QSize size, QSaveFile& out, const QString& title) {
  QSvgGenerator svg;
  svg.setOutputDevice(&out);
  svg.setSize(size);
  svg.setViewBox(QRect(QPoint(0, 0), size));
  svg.setTitle(title);
  QPainter painter(&svg);
  paint(painter, QRectF(QPointF(0, 0), QSizeF(size)));
}

void writePdf(const FigurePainter& paint, QSize size, QSaveFile& out, const QString& title) {
  QPdfWriter pdf(&out);
  pdf.setTitle(title);
  pdf.setResolution(96);
  pdf.setPageSize(QPageSize(QSizeF(size) / 96.0 * 25.4, QPageSize::Millimeter));
  pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
  QPainter painter(&pdf);
  paint(painter, QRectF(QPointF(0, 0), QSizeF(size)));
}

}  // namespace

QString exportFigure(const FigurePainter& paint, QSize size, const QString& file,
                     const QString& title) {
  const QString suffix = QFileInfo(file).suffix().toLower();
  if (suffix != QLatin1String("png") && suffix != QLatin1String("svg") &&
      suffix != QLatin1String("pdf"))
    return Text::tr("unknown image format '.%1' (use .png, .svg or .pdf)").arg(suffix);
  if (size.isEmpty())
    return Text::tr("the figure is empty (0 x 0 pixels)");
  QSaveFile out(file);
  if (!out.open(QIODevice::WriteOnly))
    return out.errorString();
  if (suffix == QLatin1String("png")) {
    if (QString problem = writePng(paint, size, out); !problem.isEmpty())
      return problem;
  } else if (suffix == QLatin1String("svg")) {
    writeSvg(paint, size, out, title);
  } else {
    writePdf(paint, size, out, title);
  }
  if (!out.commit())
    return out.errorString();
  return {};
}

QString exportWidgetFigure(QWidget& widget, const QString& file, const QString& title) {
  const QSize size = widget.size();
  return exportFigure(
      [&widget, size](QPainter& painter, const QRectF& target) {
        painter.save();
        painter.translate(target.topLeft());
        painter.scale(target.width() / size.width(), target.height() / size.height());
        widget.render(&painter, QPoint(), QRegion(), QWidget::DrawChildren);
        painter.restore();
      },
      size, file, title);
}

QString figureFileFilter() {
  return Text::tr("PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)");
}

}  // namespace bd
