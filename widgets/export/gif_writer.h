// SPDX-License-Identifier: MIT
// The animated GIF behind AnimationWriter (giflib): GIF89a, looping, each frame with its own
// 256-colour palette (the most used colours of the frame; every other colour mapped to the
// nearest of them), the delay of the frame rate in hundredths of a second.
#pragma once

#include "widgets/export/animation_writer.h"

struct GifFileType;

namespace bd {

class GifWriter final : public AnimationWriter {
 public:
  GifWriter(QString target, QString temporary, QSize size, int fps);
  ~GifWriter() override;

 private:
  bool writeFrame(const QImage& frame) override;
  bool close() override;
  GifFileType* m_gif = nullptr;
  int m_delay = 25;  // hundredths of a second
};

}  // namespace bd
