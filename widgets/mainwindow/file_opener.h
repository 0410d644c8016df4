// SPDX-License-Identifier: MIT
// Reads a map or scenario file in a worker thread (readDocumentFile), so opening a 4000 x 4000 map
// keeps the window responsive; the GUI thread only takes the result, through its inbox. One file at
// a time.
#pragma once

#include <QObject>
#include <QString>
#include <memory>
#include <optional>
#include <string>

#include "widgets/document/document_files.h"
#include "widgets/threading/thread_inbox.h"
#include "widgets/threading/worker_thread.h"

namespace bd {

class FileOpener : public QObject {
  Q_OBJECT

 public:
  explicit FileOpener(QObject* parent = nullptr);
  ~FileOpener() override;  // waits for a file being read

  // Starts reading `path`; false (nothing started) while another file is being read.
  bool open(const QString& path, const std::string& defaultPlanner);
  bool isBusy() const { return m_busy; }
  QString pendingPath() const { return m_path; }

 signals:
  // Exactly one of the two per open(), in the GUI thread.
  void opened(const QString& path, std::shared_ptr<bd::DocumentContents> contents);
  void failed(const QString& path, const QString& message);

 private:
  struct Outcome {
    std::shared_ptr<DocumentContents> contents;
    QString error;
  };
  void deliver(const Outcome& outcome);

  ThreadInbox m_inbox;  // the GUI thread's: the reader posts its outcome here
  WorkerThread m_reader{QStringLiteral("map reader")};  // ends (destroyed) before m_inbox
  QString m_path;
  bool m_busy = false;
};

}  // namespace bd
