// SPDX-License-Identifier: MIT
// The inbox of the thread a QObject lives in: a closure posted from any thread runs in the inbox's
// thread, after every closure posted before it. It is how work and results cross between the GUI
// thread and the workers (the planning worker, the robot link, the background readers).
//
// Why not QMetaObject::invokeMethod with a functor, or a queued signal with arguments: Qt hands
// those over through its own futex-based locks, which ThreadSanitizer cannot see in Debian's
// uninstrumented Qt, so every hand-off was reported as a race (ISSUE15). Here the closure and all
// it carries pass through a std::mutex, which ThreadSanitizer sees; Qt only wakes the thread up,
// with an argument-less queued call that carries none of our data.
#pragma once

#include <QObject>
#include <deque>
#include <functional>
#include <mutex>
#include <type_traits>

namespace bd {

class ThreadInbox : public QObject {
  Q_OBJECT

 public:
  using Task = std::function<void()>;
  explicit ThreadInbox(QObject* parent = nullptr) : QObject(parent) {}
  ~ThreadInbox() override;

  // Any thread: runs `task` in this object's thread (moveToThread moves the inbox with its
  // parent). Tasks still waiting when the inbox is deleted are dropped, as Qt drops the queued
  // calls of a deleted object.
  void post(Task task);

  // Connects `signal` of `sender`, emitted in any thread, to `slot`, run in this inbox's thread
  // with copies of the signal's arguments. The inbox must outlive the sender's emissions.
  template <typename Sender, typename... Args, typename Slot>
  void relay(Sender* sender, void (Sender::*signal)(Args...), Slot slot) {
    QObject::connect(
        sender, signal, sender,
        [this, slot](Args... args) {  // runs in the emitting thread, as the sender emits
          post([slot, ... copies = std::decay_t<Args>(args)] { slot(copies...); });
        },
        Qt::DirectConnection);
  }

 private:
  Q_INVOKABLE void drain();  // in this object's thread: runs what has been posted, in order

  std::mutex m_mutex;
  std::deque<Task> m_tasks;
  bool m_wakeQueued = false;  // a drain() is on its way: a post need not queue another
};

}  // namespace bd
