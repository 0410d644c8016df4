// SPDX-License-Identifier: MIT
#include "widgets/threading/thread_inbox.h"

#include <QPointer>
#include <utility>

namespace bd {

ThreadInbox::~ThreadInbox() {
  // Under the lock: the last post() from another thread (whose thread may have ended since, Qt
  // giving no ordering ThreadSanitizer sees) is ordered before the tasks are dropped.
  const std::lock_guard lock(m_mutex);
  m_tasks.clear();
}

void ThreadInbox::post(Task task) {
  const std::lock_guard lock(m_mutex);  // held while waking too: all of post() is ordered
  m_tasks.push_back(std::move(task));
  if (!std::exchange(m_wakeQueued, true))  // by name: the queued call is Qt's memory, none of ours
    QMetaObject::invokeMethod(this, "drain", Qt::QueuedConnection);
}

void ThreadInbox::drain() {
  std::deque<Task> batch;
  {
    const std::lock_guard lock(m_mutex);
    batch.swap(m_tasks);
    m_wakeQueued = false;  // what is posted from now on queues its own drain()
  }
  const QPointer<ThreadInbox> alive(this);
  for (Task& task : batch) {
    task();
    if (!alive)
      return;  // a task deleted the inbox's owner: the rest is dropped with it
  }
}

}  // namespace bd
