// SPDX-License-Identifier: MIT
// How the start and the goal look in every view (the map canvas, the block figure, the 2-D and 3-D
// field views): one definition, so a class never sees the start green in one window and red in
// the next. A disc in the marker's colour with a white rim and its letter (S, G) in white.
#pragma once

#include <QColor>
#include <QFont>
#include <QPainter>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <algorithm>
#include <cmath>

namespace bd::markers {

enum class Marker { Start, Goal };

inline QColor startColour() {
  return QColor(30, 170, 60);
}  // green: where the robot sets off
inline QColor goalColour() {
  return QColor(220, 45, 45);
}  // red: where it must arrive
inline QColor colourOf(Marker m) {
  return m == Marker::Start ? startColour() : goalColour();
}
inline QString letterOf(Marker m) {
  return m == Marker::Start ? QStringLiteral("S") : QStringLiteral("G");
}
// The path's colour in the field views (the canvas colours its segments by kind).
inline QColor pathColour() {
  return QColor(25, 110, 235);
}

// Paints one marker of `radius` (device pixels of `painter`) centred on `centre`.
inline void paintMarker(QPainter& painter, Marker m, QPointF centre, double radius) {
  painter.save();
  painter.setRenderHint(QPainter::Antialiasing, true);
  painter.setPen(QPen(Qt::white, std::max(1.0, radius * 0.25)));
  painter.setBrush(colourOf(m));
  painter.drawEllipse(centre, radius, radius);
  QFont font = painter.font();
  font.setBold(true);
  font.setPixelSize(std::max(1, static_cast<int>(std::lround(radius * 1.25))));
  painter.setFont(font);
  painter.setPen(Qt::white);
  painter.drawText(QRectF(centre.x() - radius, centre.y() - radius, 2 * radius, 2 * radius),
                   Qt::AlignCenter, letterOf(m));
  painter.restore();
}

}  // namespace bd::markers
