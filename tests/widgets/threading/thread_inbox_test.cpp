// SPDX-License-Identifier: MIT
#include "widgets/threading/thread_inbox.h"

#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QTest>
#include <QThread>
#include <atomic>
#include <memory>
#include <thread>
#include <vector>

#include "widgets/threading/worker_thread.h"

namespace bd {
namespace {

// Processes this thread's events until `done` or 5 s.
template <typename Done>
bool waitUntil(Done done) {
  for (int i = 0; i < 500 && !done(); ++i)
    QTest::qWait(10);
  return done();
}

TEST(ThreadInbox, RunsWhatEveryThreadPostsInTheInboxsThreadInTheOrderEachPostedIt) {
  ThreadInbox inbox;
  constexpr int kThreads = 4;
  constexpr int kTasks = 500;
  std::vector<std::vector<int>> seen(kThreads);  // touched in this thread only, by the tasks
  std::atomic<int> wrongThread{0};
  const QThread* const gui = QThread::currentThread();
  std::vector<std::thread> posters;
  for (int t = 0; t < kThreads; ++t)
    posters.emplace_back([&, t] {
      for (int i = 0; i < kTasks; ++i)
        inbox.post([&, t, i] {
          if (QThread::currentThread() != gui)
            ++wrongThread;
          seen[t].push_back(i);
        });
    });
  for (auto& p : posters)
    p.join();
  ASSERT_TRUE(waitUntil([&] {
    std::size_t n = 0;
    for (const auto& s : seen)
      n += s.size();
    return n == std::size_t(kThreads * kTasks);
  }));
  EXPECT_EQ(wrongThread.load(), 0);
  for (const auto& s : seen) {
    ASSERT_EQ(s.size(), std::size_t(kTasks));
    for (int i = 0; i < kTasks; ++i)
      EXPECT_EQ(s[i], i);
  }
}

TEST(ThreadInbox, ATaskPostedWhileTheInboxDrainsRunsAfterTheOnesBeforeIt) {
  ThreadInbox inbox;
  std::vector<int> order;
  inbox.post([&] {
    order.push_back(1);
    inbox.post([&] { order.push_back(3); });
  });
  inbox.post([&] { order.push_back(2); });
  ASSERT_TRUE(waitUntil([&] { return order.size() == 3; }));
  EXPECT_EQ(order, (std::vector<int>{1, 2, 3}));
}

TEST(ThreadInbox, WhatIsStillQueuedWhenTheInboxIsDeletedIsDroppedNotRun) {
  int ran = 0;
  auto inbox = std::make_unique<ThreadInbox>();
  inbox->post([&] { ++ran; });
  inbox.reset();
  QCoreApplication::processEvents();
  QTest::qWait(20);
  EXPECT_EQ(ran, 0);
}

TEST(ThreadInbox, ATaskThatDeletesTheInboxEndsItsBatch) {
  int ran = 0;
  auto* inbox = new ThreadInbox;
  inbox->post([&] {
    ++ran;
    delete inbox;
  });
  inbox->post([&] { ++ran; });  // in the same batch, after the inbox is gone
  QTest::qWait(50);
  EXPECT_EQ(ran, 1);
}

TEST(WorkerThread, RunsItsTasksInItsOwnThreadAndHandsTheResultBack) {
  ThreadInbox gui;
  std::vector<int> results;  // this thread's
  const QThread* const here = QThread::currentThread();
  std::atomic<bool> elsewhere{true};
  {
    WorkerThread worker(QStringLiteral("test worker"));
    for (int i = 0; i < 10; ++i)
      worker.post([&, i] {
        if (QThread::currentThread() == here)
          elsewhere = false;
        const int square = i * i;  // the work
        gui.post([&, square] { results.push_back(square); });
      });
    ASSERT_TRUE(waitUntil([&] { return results.size() == 10; }));
  }
  EXPECT_TRUE(elsewhere.load());
  for (int i = 0; i < 10; ++i)
    EXPECT_EQ(results[i], i * i);
}

TEST(WorkerThread, ItsEndWaitsForTheRunningTask) {
  std::atomic<bool> finished{false};
  std::atomic<bool> started{false};
  {
    WorkerThread worker(QStringLiteral("test worker"));
    worker.post([&] {
      started = true;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      finished = true;
    });
    ASSERT_TRUE(waitUntil([&] { return started.load(); }));
  }
  EXPECT_TRUE(finished.load());
}

}  // namespace
}  // namespace bd
