// SPDX-License-Identifier: MIT
// The MP4 video behind AnimationWriter: OpenCV's cv::VideoWriter through FFmpeg, H.264 ('avc1')
// where the FFmpeg has an encoder for it, else MPEG-4 Part 2 ('mp4v'); the frame's sides rounded
// down to even (the encoders' 4:2:0 needs them).
#pragma once

#include <memory>

#include "widgets/export/animation_writer.h"

namespace bd {

class Mp4Writer final : public AnimationWriter {
 public:
  Mp4Writer(QString target, QString temporary, QSize size, int fps);
  ~Mp4Writer() override;
  // The codec in use: "avc1" or "mp4v" (empty when none opened).
  QString codec() const { return m_codec; }

 private:
  bool writeFrame(const QImage& frame) override;
  bool close() override;
  struct Video;
  std::unique_ptr<Video> m_video;
  QString m_codec;
};

}  // namespace bd
