// SPDX-License-Identifier: MIT
#include "widgets/threading/worker_thread.h"

namespace bd {

WorkerThread::WorkerThread(const QString& name) : m_inbox(new ThreadInbox) {
  m_thread.setObjectName(name);
  m_inbox->moveToThread(&m_thread);
  m_thread.start();
}

WorkerThread::~WorkerThread() {
  m_thread.quit();
  m_thread.wait();
  delete m_inbox;  // its thread has ended: nothing runs in it any more
}

}  // namespace bd
