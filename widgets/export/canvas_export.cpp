// SPDX-License-Identifier: MIT
#include "widgets/export/canvas_export.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QImage>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>
#include <QSvgGenerator>
#include <algorithm>

#include "widgets/canvas/map_canvas.h"
#include "widgets/document/map_document.h"

namespace bd {

namespace {

QSize outputSize(const OccupancyGrid& map) {
  const int longest = std::max(1, std::max(map.width(), map.height()));
  const double scale = std::clamp(4096.0 / longest, 1.0, 4.0);
  return {std::max(1, static_cast<int>(map.width() * scale)),
          std::max(1, static_cast<int>(map.height() * scale))};
}

}  // namespace

QString exportCanvasImage(const MapCanvas& canvas, const QString& file) {
  const QString suffix = QFileInfo(file).suffix().toLower();
  const QSize size = outputSize(canvas.document()->map());
  QSaveFile out(file);
  if (suffix != QLatin1String("png") && suffix != QLatin1String("svg") &&
      suffix != QLatin1String("pdf"))
    return QCoreApplication::translate("CanvasExport",
                                       "unknown image format '.%1' (use .png, .svg or .pdf)")
        .arg(suffix);
  if (!out.open(QIODevice::WriteOnly))
    return out.errorString();
  if (suffix == QLatin1String("png")) {
    QImage image(size, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    {
      QPainter painter(&image);
      canvas.renderScene(painter, QRectF(QPointF(0, 0), QSizeF(size)));
    }
    if (!image.save(&out, "PNG"))
      return QCoreApplication::translate("CanvasExport", "could not encode the PNG image");
  } else if (suffix == QLatin1String("svg")) {
    QSvgGenerator svg;
    svg.setOutputDevice(&out);
    svg.setSize(size);
    svg.setViewBox(QRect(QPoint(0, 0), size));
    svg.setTitle(QStringLiteral("Bulldozer Studio map"));
    QPainter painter(&svg);
    canvas.renderScene(painter, QRectF(QPointF(0, 0), QSizeF(size)));
  } else {
    QPdfWriter pdf(&out);
    pdf.setTitle(QStringLiteral("Bulldozer Studio map"));
    pdf.setResolution(96);
    pdf.setPageSize(QPageSize(QSizeF(size) / 96.0 * 25.4, QPageSize::Millimeter));
    pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
    QPainter painter(&pdf);
    canvas.renderScene(painter, QRectF(QPointF(0, 0), QSizeF(size)));
  }
  if (!out.commit())
    return out.errorString();
  return {};
}

}  // namespace bd
