// SPDX-License-Identifier: MIT
// A thread of its own with an inbox: closures posted to it run there, one after another, in order.
// For work that must not hold up the GUI thread (planning, the robot link, reading a map file,
// simulating the robot); a closure gives its result back by posting to the GUI thread's inbox.
// Unlike QtConcurrent's thread pool, every hand-off (the closure in, the result out, the thread's
// end) is one ThreadSanitizer sees (thread_inbox.h says why that matters).
#pragma once

#include <QString>
#include <QThread>

#include "widgets/threading/thread_inbox.h"

namespace bd {

class WorkerThread {
 public:
  explicit WorkerThread(const QString& name);
  ~WorkerThread();  // lets the running closure finish, drops the queued ones, ends the thread
  WorkerThread(const WorkerThread&) = delete;
  WorkerThread& operator=(const WorkerThread&) = delete;

  void post(ThreadInbox::Task task) { m_inbox->post(std::move(task)); }
  // Moves `object` (parentless, of the calling thread) into this thread, where it is deleted when
  // the thread ends: for a worker with signals, timers or sockets, reached through post().
  void adopt(QObject* object);
  QThread* thread() { return &m_thread; }

 private:
  QThread m_thread;
  ThreadInbox* m_inbox;  // lives in m_thread
};

}  // namespace bd
