// SPDX-License-Identifier: MIT
#include "widgets/export/gif_writer.h"

#include <gif_lib.h>

#include <QCoreApplication>
#include <QFile>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace bd {

namespace {

constexpr int kPaletteSize = 256;  // a GIF colour map's size is a power of two

int binOf(const std::uint8_t* rgb) {
  return (rgb[0] >> 3) << 10 | (rgb[1] >> 3) << 5 | (rgb[2] >> 3);
}

struct IndexedFrame {
  std::vector<GifColorType> palette;
  std::vector<GifByteType> pixels;  // row-major, one index per pixel
};

// The frame's most used colours (5 bits a channel, each the mean of its pixels) as the palette,
// every pixel the nearest entry: a view's flat fills stay exact, its antialiased edges close.
IndexedFrame indexFrame(const QImage& frame) {
  const int w = frame.width(), h = frame.height();
  constexpr int kBins = 1 << 15;
  std::vector<std::uint32_t> count(kBins, 0);
  std::vector<std::array<std::uint64_t, 3>> sum(kBins, {0, 0, 0});
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* p = frame.constScanLine(y);
    for (int x = 0; x < w; ++x, p += 3) {
      const int b = binOf(p);
      ++count[b];
      sum[b][0] += p[0];
      sum[b][1] += p[1];
      sum[b][2] += p[2];
    }
  }
  std::vector<int> used;
  for (int b = 0; b < kBins; ++b)
    if (count[b])
      used.push_back(b);
  const std::size_t kept = std::min<std::size_t>(used.size(), kPaletteSize);
  std::partial_sort(used.begin(), used.begin() + static_cast<std::ptrdiff_t>(kept), used.end(),
                    [&](int a, int b) { return count[a] > count[b]; });
  IndexedFrame out;
  out.palette.assign(kPaletteSize, GifColorType{0, 0, 0});
  std::vector<int> lookup(kBins, -1);
  for (std::size_t i = 0; i < kept; ++i) {
    const int b = used[i];
    for (int c = 0; c < 3; ++c) {
      const auto mean = static_cast<GifByteType>(sum[b][c] / count[b]);
      (c == 0 ? out.palette[i].Red : c == 1 ? out.palette[i].Green : out.palette[i].Blue) = mean;
    }
    lookup[b] = static_cast<int>(i);
  }
  auto nearest = [&](int b) {
    const int r = (b >> 10 & 31) * 8 + 4, g = (b >> 5 & 31) * 8 + 4, bl = (b & 31) * 8 + 4;
    int best = 0, bestDistance = 1 << 30;
    for (std::size_t i = 0; i < kept; ++i) {
      const GifColorType& c = out.palette[i];
      const int d =
          (c.Red - r) * (c.Red - r) + (c.Green - g) * (c.Green - g) + (c.Blue - bl) * (c.Blue - bl);
      if (d < bestDistance) {
        bestDistance = d;
        best = static_cast<int>(i);
      }
    }
    return best;
  };
  out.pixels.resize(static_cast<std::size_t>(w) * h);
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* p = frame.constScanLine(y);
    for (int x = 0; x < w; ++x, p += 3) {
      int& index = lookup[binOf(p)];
      if (index < 0)
        index = nearest(binOf(p));
      out.pixels[static_cast<std::size_t>(y) * w + x] = static_cast<GifByteType>(index);
    }
  }
  return out;
}

}  // namespace

GifWriter::GifWriter(QString target, QString temporary, QSize size, int fps)
    : AnimationWriter(std::move(target), std::move(temporary), size),
      m_delay(std::max(2, static_cast<int>(std::lround(100.0 / std::max(1, fps))))) {
  int error = 0;
  m_gif = EGifOpenFileName(QFile::encodeName(temporaryPath()).constData(), false, &error);
  if (!m_gif) {
    m_problem = QCoreApplication::translate("AnimationWriter", "%1: %2")
                    .arg(temporaryPath(), QString::fromUtf8(GifErrorString(error)));
    return;
  }
  EGifSetGifVersion(m_gif, true);  // GIF89a: delays and the loop
  if (EGifPutScreenDesc(m_gif, size.width(), size.height(), 8, 0, nullptr) == GIF_ERROR) {
    m_problem = QCoreApplication::translate("AnimationWriter", "%1: %2")
                    .arg(temporaryPath(), QString::fromUtf8(GifErrorString(m_gif->Error)));
    return;
  }
  // The NETSCAPE2.0 application block: loop for ever, as slides expect.
  static const GifByteType kNetscape[] = "NETSCAPE2.0";
  static const GifByteType kLoop[] = {1, 0, 0};
  EGifPutExtensionLeader(m_gif, APPLICATION_EXT_FUNC_CODE);
  EGifPutExtensionBlock(m_gif, 11, kNetscape);
  EGifPutExtensionBlock(m_gif, 3, kLoop);
  EGifPutExtensionTrailer(m_gif);
}

GifWriter::~GifWriter() {
  if (m_gif) {
    int error = 0;
    EGifCloseFile(m_gif, &error);
  }
}

bool GifWriter::writeFrame(const QImage& frame) {
  if (!m_gif)
    return false;
  GraphicsControlBlock control{};
  control.DisposalMode = DISPOSE_DO_NOT;
  control.UserInputFlag = false;
  control.DelayTime = m_delay;
  control.TransparentColor = NO_TRANSPARENT_COLOR;
  GifByteType extension[4];
  const std::size_t length = EGifGCBToExtension(&control, extension);
  if (EGifPutExtension(m_gif, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(length), extension) ==
      GIF_ERROR)
    return false;
  IndexedFrame indexed = indexFrame(frame);
  ColorMapObject* map = GifMakeMapObject(kPaletteSize, indexed.palette.data());
  const int w = frame.width(), h = frame.height();
  const bool described = EGifPutImageDesc(m_gif, 0, 0, w, h, false, map) != GIF_ERROR;
  GifFreeMapObject(map);  // the image descriptor keeps a copy
  if (!described)
    return false;
  for (int y = 0; y < h; ++y)
    if (EGifPutLine(m_gif, indexed.pixels.data() + static_cast<std::size_t>(y) * w, w) == GIF_ERROR)
      return false;
  return true;
}

bool GifWriter::close() {
  int error = 0;
  const bool ok = EGifCloseFile(m_gif, &error) == GIF_OK;
  m_gif = nullptr;
  if (!ok)
    m_problem = QCoreApplication::translate("AnimationWriter", "%1: %2")
                    .arg(temporaryPath(), QString::fromUtf8(GifErrorString(error)));
  return ok;
}

}  // namespace bd
