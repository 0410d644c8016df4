// SPDX-License-Identifier: MIT
#include "app/studio/harness/animation_shot.h"

#include <QEventLoop>
#include <QFileInfo>
#include <QGuiApplication>
#include <QTimer>
#include <cstdio>

#include "app/studio/harness/dock_screenshot.h"
#include "widgets/export/animation_writer.h"
#include "widgets/fieldview/field_view_3d.h"
#include "widgets/fieldview/fill_explorer.h"
#include "widgets/fieldview/fill_stepper.h"

namespace bd {

bool parseAnimationShot(const ScreenshotRequest& request, AnimationRequest* out, QString* error) {
  if (!request.animation) {
    *error = QStringLiteral("--steps and --fps need --export-animation FILE");
    return false;
  }
  out->file = *request.animation;
  const QString suffix = QFileInfo(out->file).suffix().toLower();
  if (!AnimationWriter::suffixes().contains(suffix)) {
    *error =
        QStringLiteral("--export-animation: '%1' is not a .gif or an .mp4 file").arg(out->file);
    return false;
  }
  if (request.dock.value_or(QString()) != QLatin1String("fill")) {
    *error = QStringLiteral("--export-animation needs --dock fill");
    return false;
  }
  if (request.tab)
    out->tab = *request.tab;
  if (!FillExplorer::tabNames().contains(out->tab)) {
    *error = QStringLiteral("--tab: no tab '%1' (%2)")
                 .arg(out->tab, FillExplorer::tabNames().join(QStringLiteral(", ")));
    return false;
  }
  if (out->tab == QLatin1String("field3d") && !FieldView3D::platformSupports3D()) {
    *error = QStringLiteral(
                 "--tab field3d: the 3-D view needs OpenGL, which the '%1' platform "
                 "has not; run under xvfb-run with QT_QPA_PLATFORM=xcb")
                 .arg(QGuiApplication::platformName());
    return false;
  }
  if (request.step) {
    *error = QStringLiteral("--export-animation takes --steps A..B, not --step");
    return false;
  }
  if (request.steps) {
    QString problem;
    if (!parseStepRange(*request.steps, &out->first, &out->last, &problem)) {
      *error = QStringLiteral("--steps: %1").arg(problem);
      return false;
    }
  }
  if (request.fps) {
    bool ok = false;
    out->fps = request.fps->toInt(&ok);
    if (!ok || out->fps < 1 || out->fps > kMaxAnimationFps) {
      *error = QStringLiteral("--fps: '%1' is not 1..%2 frames per second")
                   .arg(*request.fps)
                   .arg(kMaxAnimationFps);
      return false;
    }
  }
  return true;
}

int exportDockAnimation(MainWindow& window, const AnimationRequest& request) {
  QString problem;
  FillExplorer* explorer = waitForFill(window, &problem);
  if (!explorer) {
    std::fprintf(stderr, "bulldozer-studio: %s\n", qPrintable(problem));
    return 1;
  }
  const int count = explorer->stepper()->stepCount();
  if (request.last > count) {
    std::fprintf(stderr, "bulldozer-studio: --steps %d..%d: the Fill dock has steps 0..%d\n",
                 request.first, request.last, count);
    return 1;
  }
  QEventLoop loop;  // the queued replots, the 3-D surface's first frames
  QTimer::singleShot(600, &loop, &QEventLoop::quit);
  loop.exec();
  const AnimationResult result = exportAnimation(*explorer, request);
  if (!result.written) {
    std::fprintf(stderr, "bulldozer-studio: --export-animation: %s\n", qPrintable(result.problem));
    return 1;
  }
  std::printf("bulldozer-studio: wrote %d frames (steps %d..%d) to %s\n", result.frames,
              request.first, request.last < 0 ? count : request.last, qPrintable(request.file));
  return 0;
}

}  // namespace bd
