// SPDX-License-Identifier: MIT
// Dev program: renders each field view of one planner run to PNG, to look at them as a user would
// and to make the README's screenshots. Run it under a real X server for the 3-D view:
//   xvfb-run -a -s "-screen 0 1600x1000x24" build/tools/fieldview_render --map maps/map4.yaml
//       --block 10 --out /tmp/fieldview
// Without an OpenGL platform (QT_QPA_PLATFORM=offscreen) the 3-D images are skipped.
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QTabWidget>
#include <cstdio>
#include <exception>

#include "planner/bulldozer/bulldoze.h"
#include "planner/core/input_error.h"
#include "planner/map/map_io.h"
#include "widgets/fieldview/block_view.h"
#include "widgets/fieldview/field_view_2d.h"
#include "widgets/fieldview/field_view_3d.h"
#include "widgets/fieldview/fill_explorer.h"
#include "widgets/fieldview/fill_stepper.h"

namespace {

bool save(const QImage& image, const QString& path) {
  if (image.isNull() || !image.save(path)) {
    std::fprintf(stderr, "fieldview_render: could not write %s\n", qPrintable(path));
    return false;
  }
  std::printf("%s (%dx%d)\n", qPrintable(path), image.width(), image.height());
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QCommandLineParser parser;
  parser.setApplicationDescription("Renders the field views of one fill to PNG files.");
  parser.addHelpOption();
  parser.addOption({"map", "The map file.", "FILE", "maps/map4.yaml"});
  parser.addOption({"block", "Block size s in pixels.", "N", "10"});
  parser.addOption({"fill", "paper or flood.", "NAME", "paper"});
  parser.addOption({"connectivity", "geometric or free.", "NAME", "geometric"});
  parser.addOption({"step", "The trace step the step images show.", "K", "1"});
  parser.addOption({"out", "The output directory.", "DIR", "fieldview-render"});
  parser.process(app);

  bd::FillScene scene;
  try {
    const bd::LoadedMap loaded = bd::loadMap(parser.value("map").toStdString());
    if (!loaded.goal)
      throw bd::InputError(loaded.path + ": no default goal in the map file");
    const bd::FieldParameters params;
    const int s = parser.value("block").toInt();
    const bd::Connectivity connectivity = parser.value("connectivity") == "free"
                                              ? bd::Connectivity::Free
                                              : bd::Connectivity::Geometric;
    const bd::Result run = bd::bulldoze(
        loaded.grid, *loaded.goal, s, connectivity,
        bd::fillOptionsFor(parser.value("fill") == "flood" ? bd::FillStrategy::PriorityFlood
                                                           : bd::FillStrategy::PaperRamp,
                           params),
        params);
    const bd::BulldozerArtifacts& a = *run.artifacts;
    scene = bd::makeFillScene(loaded.grid, a.field, a.blocks, a.goalBlock, a.fill, *loaded.goal,
                              loaded.start);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fieldview_render: %s\n", e.what());
    return 1;
  }
  const QString out = parser.value("out");
  QDir().mkpath(out);
  const int k = parser.value("step").toInt();
  std::printf("%d blocks, %zu fill steps\n", scene.blocks.count(), scene.fill.trace.size());
  for (std::size_t i = 0; i < std::min<std::size_t>(scene.fill.trace.size(), 12); ++i) {
    const bd::FillEvent& e = scene.fill.trace[i];
    std::printf("  %s\n", qPrintable(bd::describeStep(&e, e.k, scene.fill.trace.size())));
  }
  bool ok = true;

  bd::FillExplorer explorer;
  explorer.resize(980, 900);
  explorer.setScene(scene);
  bd::FillStepper* stepper = explorer.stepper();

  bd::FieldView2D* field2D = explorer.fieldView2D();
  field2D->setStage(bd::FieldStage::BeforeFill);
  for (auto [scale, name] : {std::pair{bd::FieldScale::Clipped, "clipped"},
                             std::pair{bd::FieldScale::Logarithmic, "log"},
                             std::pair{bd::FieldScale::Linear, "linear"}}) {
    field2D->setScale(scale);
    ok &= save(field2D->renderPlot(QSize(760, 640)),
               out + QString("/field2d_before_%1.png").arg(name));
  }
  field2D->setScale(bd::FieldScale::Clipped);
  field2D->setStage(bd::FieldStage::AfterFill);
  ok &= save(field2D->renderPlot(QSize(760, 640)), out + "/field2d_after_clipped.png");
  field2D->setScale(bd::FieldScale::Logarithmic);
  ok &= save(field2D->renderPlot(QSize(760, 640)), out + "/field2d_after_log.png");

  bd::BlockView* blocks = explorer.blockView();
  stepper->first();
  blocks->resize(720, 740);
  ok &= save(blocks->grab().toImage(), out + "/blocks_before.png");
  stepper->setStep(k);
  ok &= save(blocks->grab().toImage(), out + QString("/blocks_step%1.png").arg(k));
  stepper->last();
  ok &= save(blocks->grab().toImage(), out + "/blocks_after.png");

  stepper->setStep(k);
  explorer.tabs()->setCurrentIndex(0);
  explorer.show();
  app.processEvents();
  ok &= save(explorer.grab().toImage(), out + QString("/explorer_step%1.png").arg(k));
  explorer.tabs()->setCurrentIndex(1);
  app.processEvents();
  ok &= save(explorer.grab().toImage(), out + QString("/explorer_field_step%1.png").arg(k));

  bd::FieldView3D* field3D = explorer.fieldView3D();
  if (bd::FieldView3D::platformSupports3D()) {
    explorer.tabs()->setCurrentIndex(2);
    app.processEvents();
    field3D->setStage(bd::FieldStage::BeforeFill);
    ok &= save(field3D->renderImage(QSize(900, 700)), out + "/field3d_before.png");
    stepper->last();
    field3D->setStage(bd::FieldStage::AfterFill);
    ok &= save(field3D->renderImage(QSize(900, 700)), out + "/field3d_after.png");
  } else {
    std::printf("3-D view skipped: platform %s has no OpenGL windows\n",
                qPrintable(QGuiApplication::platformName()));
  }
  return ok ? 0 : 1;
}
