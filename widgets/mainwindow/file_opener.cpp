// SPDX-License-Identifier: MIT
#include "widgets/mainwindow/file_opener.h"

#include <exception>
#include <utility>

namespace bd {

FileOpener::FileOpener(QObject* parent) : QObject(parent) {}

FileOpener::~FileOpener() = default;  // m_reader's end waits; the outcome it posts is dropped

bool FileOpener::open(const QString& path, const std::string& defaultPlanner) {
  if (isBusy())
    return false;
  m_busy = true;
  m_path = path;
  m_reader.post([this, path, defaultPlanner] {
    Outcome outcome;
    try {
      outcome.contents = std::make_shared<DocumentContents>(readDocumentFile(path, defaultPlanner));
    } catch (const std::exception& e) {
      outcome.error = QString::fromUtf8(e.what());
    }
    m_inbox.post([this, outcome] { deliver(outcome); });
  });
  return true;
}

void FileOpener::deliver(const Outcome& outcome) {
  const QString path = std::exchange(m_path, QString());
  m_busy = false;
  if (outcome.contents)
    emit opened(path, outcome.contents);
  else
    emit failed(path, outcome.error);
}

}  // namespace bd
