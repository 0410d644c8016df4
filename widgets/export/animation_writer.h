// SPDX-License-Identifier: MIT
// An animation written frame by frame: an animated GIF (giflib) or an MP4 video (OpenCV's FFmpeg
// writer), by the file's extension. The frames go to a temporary file beside the target, renamed
// over it by finish(): a failed or cancelled export leaves the target as it was.
#pragma once

#include <QImage>
#include <QSize>
#include <QString>
#include <QStringList>
#include <memory>

namespace bd {

class AnimationWriter {
 public:
  // Opens `file` (.gif or .mp4) for frames of `size` at `fps` frames per second; null, with the
  // problem in *problem, when it cannot be written.
  static std::unique_ptr<AnimationWriter> open(const QString& file, QSize size, int fps,
                                               QString* problem);
  // The extensions open() writes ("gif", "mp4").
  static QStringList suffixes();
  virtual ~AnimationWriter();  // an unfinished file is removed

  // Adds a frame, scaled to frameSize() when it differs; false (see problem()) on a write error.
  bool add(const QImage& frame);
  // Closes the file and renames it over the target; false with the problem otherwise.
  bool finish(QString* problem);
  QSize frameSize() const { return m_size; }
  int frameCount() const { return m_frames; }
  QString problem() const { return m_problem; }

 protected:
  AnimationWriter(QString target, QString temporary, QSize size);
  // The frame, RGB888 at frameSize().
  virtual bool writeFrame(const QImage& frame) = 0;
  virtual bool close() = 0;
  QString temporaryPath() const { return m_temporary; }
  QString m_problem;

 private:
  QString m_target;
  QString m_temporary;
  QSize m_size;
  int m_frames = 0;
  bool m_finished = false;
};

}  // namespace bd
