// SPDX-License-Identifier: MIT
#include "widgets/mainwindow/file_opener.h"

#include <QtConcurrent/QtConcurrentRun>
#include <exception>

namespace bd {

FileOpener::FileOpener(QObject* parent) : QObject(parent) {
  connect(&m_watcher, &QFutureWatcher<Outcome>::finished, this, [this] {
    const Outcome outcome = m_watcher.result();
    const QString path = m_path;
    m_path.clear();
    if (outcome.contents)
      emit opened(path, outcome.contents);
    else
      emit failed(path, outcome.error);
  });
}

FileOpener::~FileOpener() {
  m_watcher.waitForFinished();  // the worker reads into its own values only
}

bool FileOpener::open(const QString& path, const std::string& defaultPlanner) {
  if (isBusy())
    return false;
  m_path = path;
  m_watcher.setFuture(QtConcurrent::run([path, defaultPlanner]() -> Outcome {
    try {
      return {std::make_shared<DocumentContents>(readDocumentFile(path, defaultPlanner)), {}};
    } catch (const std::exception& e) {
      return {nullptr, QString::fromUtf8(e.what())};
    }
  }));
  return true;
}

}  // namespace bd
