// SPDX-License-Identifier: MIT
// One writer for every figure the application exports (the canvas, the field views, the compare
// chart): PNG, SVG or PDF chosen by the file extension, written atomically (QSaveFile), so a failed
// export leaves an existing file as it was.
#pragma once

#include <QSize>
#include <QString>
#include <functional>

class QPainter;
class QRectF;
class QWidget;

namespace bd {

// Paints the figure into `target` (the whole output, in its own coordinates).
using FigurePainter = std::function<void(QPainter& painter, const QRectF& target)>;

// Returns an empty string on success, else the problem (translated). `size` is the output's size
// in pixels (PNG) or points at 96 dpi (SVG, PDF); `title` goes into the SVG and PDF metadata.
QString exportFigure(const FigurePainter& paint, QSize size, const QString& file,
                     const QString& title);

// A widget as it is on screen (QWidget::render: vector output keeps what the widget paints as
// vectors, raster buffers stay raster), at its current size.
QString exportWidgetFigure(QWidget& widget, const QString& file, const QString& title);

// "PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)", translated: for file dialogs.
QString figureFileFilter();

}  // namespace bd
