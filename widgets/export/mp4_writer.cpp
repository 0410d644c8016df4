// SPDX-License-Identifier: MIT
#include "widgets/export/mp4_writer.h"

#include <QCoreApplication>
#include <QFile>
#include <algorithm>
#include <opencv2/core.hpp>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/videoio.hpp>

namespace bd {

namespace {

QSize even(QSize size) {
  return {std::max(2, size.width() & ~1), std::max(2, size.height() & ~1)};
}

}  // namespace

struct Mp4Writer::Video {
  cv::VideoWriter writer;
};

Mp4Writer::Mp4Writer(QString target, QString temporary, QSize size, int fps)
    : AnimationWriter(std::move(target), std::move(temporary), even(size)),
      m_video(std::make_unique<Video>()) {
  const QSize s = frameSize();
  const std::string path = QFile::encodeName(temporaryPath()).toStdString();
  // A codec the FFmpeg lacks is not an error here: the next is tried, without OpenCV's warning.
  const auto level = cv::utils::logging::getLogLevel();
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  for (const char* codec : {"avc1", "mp4v"}) {
    const int fourcc = cv::VideoWriter::fourcc(codec[0], codec[1], codec[2], codec[3]);
    if (m_video->writer.open(path, cv::CAP_FFMPEG, fourcc, std::max(1, fps),
                             cv::Size(s.width(), s.height()), true)) {
      m_codec = QString::fromLatin1(codec);
      break;
    }
  }
  cv::utils::logging::setLogLevel(level);
  if (m_codec.isEmpty()) {
    QFile::remove(temporaryPath());
    m_problem = QCoreApplication::translate(
                    "AnimationWriter",
                    "%1: OpenCV's video writer has no MP4 encoder (FFmpeg's H.264 or MPEG-4)")
                    .arg(temporaryPath());
  }
}

Mp4Writer::~Mp4Writer() = default;

bool Mp4Writer::writeFrame(const QImage& frame) {
  const QImage bgr = frame.convertToFormat(QImage::Format_BGR888);
  const cv::Mat mat(bgr.height(), bgr.width(), CV_8UC3, const_cast<uchar*>(bgr.constBits()),
                    static_cast<std::size_t>(bgr.bytesPerLine()));
  m_video->writer.write(mat);
  return true;
}

bool Mp4Writer::close() {
  m_video->writer.release();
  return QFile::exists(temporaryPath());
}

}  // namespace bd
