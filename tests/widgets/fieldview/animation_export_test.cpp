// SPDX-License-Identifier: MIT
// #26, animations for slides: the Fill dock's steps written as an animated GIF and as an MP4,
// decoded here with giflib and OpenCV: exactly one frame per step, the frames differ where the
// steps do, a cancelled export leaves the old file, a bad range writes nothing.
#include "widgets/fieldview/animation_export.h"

#include <gif_lib.h>
#include <gtest/gtest.h>

#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QSpinBox>
#include <QTemporaryDir>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "tests/widgets/fieldview/fieldview_fixture.h"
#include "widgets/fieldview/animation_dialog.h"
#include "widgets/fieldview/fill_explorer.h"
#include "widgets/fieldview/fill_stepper.h"

namespace bd {
namespace {

struct DecodedGif {
  int frames = 0;
  std::vector<std::vector<QRgb>> pixels;  // each frame's colours, row-major
  int width = 0, height = 0;
};

DecodedGif decodeGif(const QString& file) {
  DecodedGif out;
  int error = 0;
  GifFileType* gif = DGifOpenFileName(QFile::encodeName(file).constData(), &error);
  if (!gif)
    return out;
  if (DGifSlurp(gif) == GIF_OK) {
    out.frames = gif->ImageCount;
    out.width = gif->SWidth;
    out.height = gif->SHeight;
    for (int i = 0; i < gif->ImageCount; ++i) {
      const SavedImage& image = gif->SavedImages[i];
      const ColorMapObject* map =
          image.ImageDesc.ColorMap ? image.ImageDesc.ColorMap : gif->SColorMap;
      std::vector<QRgb> rgb;
      const int n = image.ImageDesc.Width * image.ImageDesc.Height;
      for (int p = 0; p < n; ++p) {
        const GifColorType& c = map->Colors[image.RasterBits[p]];
        rgb.push_back(qRgb(c.Red, c.Green, c.Blue));
      }
      out.pixels.push_back(std::move(rgb));
    }
  }
  DGifCloseFile(gif, &error);
  return out;
}

int differing(const std::vector<QRgb>& a, const std::vector<QRgb>& b) {
  int n = 0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    n += a[i] != b[i];
  return n;
}

struct Fixture {
  FillScene scene = testing::uScene();
  FillExplorer explorer;
  Fixture() {
    explorer.resize(640, 560);
    explorer.setScene(scene);
    explorer.show();
  }
};

TEST(AnimationExport, TheGifHasOneFramePerStepAndTheStepsDiffer) {
  Fixture f;
  QTemporaryDir dir;
  const AnimationRequest request{
      .file = dir.filePath("fill.gif"), .tab = QStringLiteral("blocks"), .first = 0, .last = 12};
  int calls = 0;
  const AnimationResult result = exportAnimation(f.explorer, request, [&](int done, int total) {
    EXPECT_EQ(total, 13);
    EXPECT_EQ(done, ++calls);
    return true;
  });
  ASSERT_TRUE(result.written) << result.problem.toStdString();
  EXPECT_EQ(result.frames, 13);
  const DecodedGif gif = decodeGif(request.file);
  ASSERT_EQ(gif.frames, 13);
  EXPECT_GT(gif.width, 300);
  // Step 0 and step 12 differ where the fill raised blocks (and in the caption); two frames of
  // the same step would not.
  EXPECT_GT(differing(gif.pixels[0], gif.pixels[12]), 2000);
  EXPECT_GT(differing(gif.pixels[0], gif.pixels[1]), 200);
  // Readable by others, as a new file is (giflib makes its files 0600).
  EXPECT_TRUE(QFile::permissions(request.file) & QFileDevice::ReadOther);
  // No temporary file is left beside it, and the explorer is back where it was.
  EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 1);
  EXPECT_EQ(f.explorer.stepper()->step(), 0);
}

TEST(AnimationExport, TheMp4HasOneFramePerStep) {
  Fixture f;
  QTemporaryDir dir;
  const AnimationRequest request{.file = dir.filePath("fill.mp4"),
                                 .tab = QStringLiteral("field2d"),
                                 .first = 2,
                                 .last = 9,
                                 .fps = 8};
  const AnimationResult result = exportAnimation(f.explorer, request);
  ASSERT_TRUE(result.written) << result.problem.toStdString();
  cv::VideoCapture video(QFile::encodeName(request.file).toStdString(), cv::CAP_FFMPEG);
  ASSERT_TRUE(video.isOpened());
  std::vector<cv::Mat> frames;
  for (cv::Mat frame; video.read(frame) && !frame.empty();)
    frames.push_back(frame.clone());
  ASSERT_EQ(frames.size(), 8u);  // steps 2..9
  EXPECT_EQ(frames.front().cols % 2, 0);
  // Step 2 and step 9 differ (lossy, so by a mean over the frame, not pixel by pixel).
  cv::Mat difference;
  cv::absdiff(frames.front(), frames.back(), difference);
  EXPECT_GT(cv::mean(difference)[0] + cv::mean(difference)[1] + cv::mean(difference)[2], 1.0);
}

TEST(AnimationExport, ACancelledExportLeavesTheOldFile) {
  Fixture f;
  QTemporaryDir dir;
  AnimationRequest request;
  request.file = dir.filePath("fill.gif");
  {
    QFile old(request.file);
    ASSERT_TRUE(old.open(QIODevice::WriteOnly));
    old.write("the old slide");
  }
  const AnimationResult result =
      exportAnimation(f.explorer, request, [](int done, int) { return done < 3; });
  EXPECT_TRUE(result.cancelled);
  EXPECT_FALSE(result.written);
  QFile old(request.file);
  ASSERT_TRUE(old.open(QIODevice::ReadOnly));
  EXPECT_EQ(old.readAll(), QByteArray("the old slide"));
  EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 1);
}

TEST(AnimationExport, ABadRequestWritesNothingAndSaysWhy) {
  Fixture f;
  QTemporaryDir dir;
  AnimationRequest request;
  request.file = dir.filePath("fill.gif");
  request.first = 5;
  request.last = 99;
  AnimationResult result = exportAnimation(f.explorer, request);
  EXPECT_FALSE(result.written);
  EXPECT_TRUE(result.problem.contains(QStringLiteral("0..12"))) << result.problem.toStdString();
  request.last = 8;
  request.file = dir.filePath("fill.png");
  result = exportAnimation(f.explorer, request);
  EXPECT_FALSE(result.written);
  EXPECT_TRUE(result.problem.contains(QStringLiteral(".gif"))) << result.problem.toStdString();
  EXPECT_TRUE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).isEmpty());
  int first = 0, last = 0;
  QString problem;
  EXPECT_TRUE(parseStepRange(QStringLiteral("3..17"), &first, &last, &problem));
  EXPECT_EQ(first, 3);
  EXPECT_EQ(last, 17);
  EXPECT_FALSE(parseStepRange(QStringLiteral("9..2"), &first, &last, &problem));
  EXPECT_FALSE(parseStepRange(QStringLiteral("-1..2"), &first, &last, &problem));
  EXPECT_FALSE(parseStepRange(QStringLiteral("two"), &first, &last, &problem));
}

// File > Export Animation's dialog: the current view and every step by default, the stepper's
// speed as the frame rate; the range stays a range.
TEST(AnimationExport, TheDialogOffersTheCurrentViewAndEveryStep) {
  Fixture f;
  f.explorer.showTab(QStringLiteral("field2d"));
  f.explorer.stepper()->setSpeed(6);
  AnimationDialog dialog(f.explorer);
  if (qEnvironmentVariableIsSet("FIELDVIEW_DUMP")) {
    dialog.adjustSize();
    dialog.grab().save(QStringLiteral("/tmp/animation_dialog.png"));
  }
  AnimationRequest r = dialog.request();
  EXPECT_EQ(r.tab, QStringLiteral("field2d"));
  EXPECT_EQ(r.first, 0);
  EXPECT_EQ(r.last, 12);
  EXPECT_EQ(r.fps, 6);
  EXPECT_EQ(dialog.suffix(), QStringLiteral("gif"));
  const QList<QSpinBox*> boxes = dialog.findChildren<QSpinBox*>();
  ASSERT_EQ(boxes.size(), 3);  // from, to, frame rate
  boxes[1]->setValue(4);
  boxes[0]->setValue(9);  // past the end: the end follows
  r = dialog.request();
  EXPECT_EQ(r.first, 9);
  EXPECT_EQ(r.last, 9);
}

}  // namespace
}  // namespace bd
