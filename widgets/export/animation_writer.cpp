// SPDX-License-Identifier: MIT
#include "widgets/export/animation_writer.h"

#include <sys/stat.h>

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <cstdio>

#include "widgets/export/gif_writer.h"
#include "widgets/export/mp4_writer.h"

namespace bd {

namespace {

// Beside the target, so the rename stays on one file system; the extension kept (the video
// writer picks its container by it).
QString temporaryFor(const QFileInfo& target) {
  return target.dir().filePath(QStringLiteral(".%1.part%2.%3")
                                   .arg(target.completeBaseName())
                                   .arg(QCoreApplication::applicationPid())
                                   .arg(target.suffix().toLower()));
}

}  // namespace

QStringList AnimationWriter::suffixes() {
  return {QStringLiteral("gif"), QStringLiteral("mp4")};
}

std::unique_ptr<AnimationWriter> AnimationWriter::open(const QString& file, QSize size, int fps,
                                                       QString* problem) {
  const QFileInfo target(file);
  const QString suffix = target.suffix().toLower();
  if (!suffixes().contains(suffix)) {
    *problem =
        QCoreApplication::translate("AnimationWriter", "%1: an animation is a .gif or an .mp4 file")
            .arg(file);
    return nullptr;
  }
  if (!target.dir().exists()) {
    *problem = QCoreApplication::translate("AnimationWriter", "%1: the folder %2 does not exist")
                   .arg(file, target.dir().path());
    return nullptr;
  }
  if (size.isEmpty()) {
    *problem = QCoreApplication::translate("AnimationWriter", "%1: there is no picture to animate")
                   .arg(file);
    return nullptr;
  }
  const QString temporary = temporaryFor(target);
  std::unique_ptr<AnimationWriter> writer;
  if (suffix == QLatin1String("gif")) {
    writer = std::make_unique<GifWriter>(file, temporary, size, fps);
  } else {
    writer = std::make_unique<Mp4Writer>(file, temporary, size, fps);
  }
  if (!writer->m_problem.isEmpty()) {
    *problem = writer->m_problem;
    return nullptr;
  }
  return writer;
}

AnimationWriter::AnimationWriter(QString target, QString temporary, QSize size)
    : m_target(std::move(target)), m_temporary(std::move(temporary)), m_size(size) {}

AnimationWriter::~AnimationWriter() {
  if (!m_finished)
    QFile::remove(m_temporary);
}

bool AnimationWriter::add(const QImage& frame) {
  if (!m_problem.isEmpty())
    return false;
  QImage rgb = frame.convertToFormat(QImage::Format_RGB888);
  rgb.setDevicePixelRatio(1.0);
  if (rgb.size() != m_size)
    rgb = rgb.scaled(m_size, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
  if (!writeFrame(rgb)) {
    if (m_problem.isEmpty())
      m_problem = QCoreApplication::translate("AnimationWriter", "%1: cannot write frame %2")
                      .arg(m_target)
                      .arg(m_frames + 1);
    return false;
  }
  ++m_frames;
  return true;
}

bool AnimationWriter::finish(QString* problem) {
  if (m_problem.isEmpty() && !close() && m_problem.isEmpty())
    m_problem =
        QCoreApplication::translate("AnimationWriter", "%1: cannot finish the file").arg(m_target);
  // giflib creates its file private (0600): the animation gets a new file's usual mode.
  if (m_problem.isEmpty()) {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    ::chmod(QFile::encodeName(m_temporary).constData(), 0666 & ~mask);
  }
  // rename(2) replaces the target in one step: a reader sees the old file or the new one.
  if (m_problem.isEmpty() && std::rename(QFile::encodeName(m_temporary).constData(),
                                         QFile::encodeName(m_target).constData()) != 0)
    m_problem =
        QCoreApplication::translate("AnimationWriter", "%1: cannot replace the file").arg(m_target);
  if (!m_problem.isEmpty()) {
    *problem = m_problem;
    return false;
  }
  m_finished = true;
  return true;
}

}  // namespace bd
