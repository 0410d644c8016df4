// SPDX-License-Identifier: MIT
#include "widgets/threading/worker_thread.h"

namespace bd {

WorkerThread::WorkerThread(const QString& name) : m_inbox(new ThreadInbox) {
  m_thread.setObjectName(name);
  adopt(m_inbox);
  m_thread.start();
}

WorkerThread::~WorkerThread() {
  m_thread.quit();
  m_thread.wait();  // the adopted objects are deleted in the thread as it ends
}

void WorkerThread::adopt(QObject* object) {
  object->moveToThread(&m_thread);
  QObject::connect(&m_thread, &QThread::finished, object, &QObject::deleteLater);
}

}  // namespace bd
