// SPDX-License-Identifier: MIT
#include "widgets/fieldview/animation_export.h"

#include <QCoreApplication>
#include <QFontMetrics>
#include <QGuiApplication>
#include <QPainter>
#include <QRegularExpression>
#include <algorithm>
#include <memory>

#include "widgets/export/animation_writer.h"
#include "widgets/fieldview/field_view_3d.h"
#include "widgets/fieldview/fill_explorer.h"
#include "widgets/fieldview/fill_stepper.h"

namespace bd {

namespace {

// The view with a band below it holding the caption (up to three lines, in the view's font).
QImage withCaption(QImage view, const QString& caption, const QFont& font) {
  view.setDevicePixelRatio(1.0);
  QFont f = font;
  f.setPixelSize(std::clamp(view.width() / 48, 12, 22));
  const QFontMetrics fm(f);
  const int pad = fm.height() / 2;
  const int band = 2 * pad + 3 * fm.lineSpacing();
  QImage out(view.width(), view.height() + band, QImage::Format_RGB32);
  out.fill(Qt::white);
  QPainter p(&out);
  p.drawImage(0, 0, view);
  const QRect strip(0, view.height(), view.width(), band);
  p.fillRect(strip, QColor(0xf3, 0xf4, 0xf6));
  p.setPen(QColor(0xd0, 0xd3, 0xd9));
  p.drawLine(strip.topLeft(), strip.topRight());
  p.setFont(f);
  p.setPen(QColor(0x1b, 0x1f, 0x27));
  p.setLayoutDirection(QGuiApplication::layoutDirection());
  p.drawText(strip.adjusted(pad, pad, -pad, -pad),
             Qt::AlignLeft | Qt::AlignVCenter | Qt::TextWordWrap, caption);
  return out;
}

}  // namespace

bool parseStepRange(const QString& text, int* first, int* last, QString* problem) {
  static const QRegularExpression range(QStringLiteral("^\\s*(\\d+)\\s*\\.\\.\\s*(\\d+)\\s*$"));
  const QRegularExpressionMatch m = range.match(text);
  bool okA = false, okB = false;
  const int a = m.hasMatch() ? m.captured(1).toInt(&okA) : 0;
  const int b = m.hasMatch() ? m.captured(2).toInt(&okB) : 0;
  if (!okA || !okB) {
    *problem =
        QCoreApplication::translate("AnimationExport", "'%1' is not a step range A..B (e.g. 0..40)")
            .arg(text);
    return false;
  }
  if (a > b) {
    *problem = QCoreApplication::translate("AnimationExport",
                                           "%1..%2 runs backwards: the first step comes first")
                   .arg(a)
                   .arg(b);
    return false;
  }
  *first = a;
  *last = b;
  return true;
}

QImage animationFrame(FillExplorer& explorer, const QString& tab, int step) {
  explorer.stepper()->setStep(step);
  explorer.showTab(tab);  // a construction step brings its own tab forward
  // The plots replot queued, the 2-D view refits queued: both land before the grab.
  QCoreApplication::processEvents();
  QCoreApplication::processEvents();
  return withCaption(explorer.grabTabView(), explorer.stepper()->text(), explorer.font());
}

AnimationResult exportAnimation(FillExplorer& explorer, const AnimationRequest& request,
                                const std::function<bool(int, int)>& progress) {
  AnimationResult result;
  FillStepper* stepper = explorer.stepper();
  const int count = stepper->stepCount();
  const int first = request.first;
  const int last = request.last < 0 ? count : request.last;
  if (!FillExplorer::tabNames().contains(request.tab)) {
    result.problem = QCoreApplication::translate("AnimationExport", "There is no view '%1' (%2)")
                         .arg(request.tab, FillExplorer::tabNames().join(QStringLiteral(", ")));
    return result;
  }
  if (first < 0 || first > last || last > count) {
    result.problem =
        QCoreApplication::translate("AnimationExport",
                                    "Steps %1..%2 are not among the Fill panel's steps 0..%3")
            .arg(first)
            .arg(last)
            .arg(count);
    return result;
  }
  if (request.fps < 1 || request.fps > kMaxAnimationFps) {
    result.problem =
        QCoreApplication::translate("AnimationExport", "%1 frames per second is not 1..%2")
            .arg(request.fps)
            .arg(kMaxAnimationFps);
    return result;
  }
  if (request.tab == QLatin1String("field3d") && !FieldView3D::platformSupports3D()) {
    result.problem = QCoreApplication::translate(
                         "AnimationExport",
                         "The 3-D view needs OpenGL, which the \"%1\" platform has not (run "
                         "under xvfb-run with QT_QPA_PLATFORM=xcb)")
                         .arg(QGuiApplication::platformName());
    return result;
  }
  const int keptStep = stepper->step();
  const QString keptTab = explorer.currentViewName();
  stepper->pause();
  const int total = last - first + 1;
  std::unique_ptr<AnimationWriter> writer;
  for (int k = first; k <= last; ++k) {
    const QImage frame = animationFrame(explorer, request.tab, k);
    if (!writer) {
      writer = AnimationWriter::open(request.file, frame.size(), request.fps, &result.problem);
      if (!writer)
        break;
    }
    if (!writer->add(frame)) {
      result.problem = writer->problem();
      break;
    }
    if (progress && !progress(k - first + 1, total)) {
      result.cancelled = true;
      break;
    }
  }
  stepper->setStep(keptStep);
  explorer.showTab(keptTab);
  if (!writer || result.cancelled || !result.problem.isEmpty())
    return result;  // the writer's destructor removes its temporary file
  result.frames = writer->frameCount();
  result.written = writer->finish(&result.problem);
  return result;
}

}  // namespace bd
