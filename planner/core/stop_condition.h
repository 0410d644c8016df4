// SPDX-License-Identifier: MIT
// A cancellable, thread-safe stop predicate (deadline, user cancel, or both), checked inside every
// planner loop. Copies share one cancel flag, so the GUI can keep a copy and cancel from its thread.
// It also carries the caller's progress observer (issue #13): a planner reports "phase k of n
// done" through reportProgress(), in its own thread; the observer must be quick and thread-safe.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>

namespace bd {

// Phases done out of total, and the name of the one just finished ("field", "fill", ...).
struct PlanProgress {
  int done = 0;
  int total = 0;
  std::string phase;
};

class StopCondition {
 public:
  using Clock = std::chrono::steady_clock;
  enum class Reason { None, Cancelled, Timeout };

  StopCondition() : m_cancelled(std::make_shared<std::atomic<bool>>(false)) {}

  static StopCondition never() { return StopCondition(); }
  static StopCondition withTimeout(std::chrono::duration<double> timeout) {
    StopCondition c;
    c.m_deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(timeout);
    return c;
  }

  // A condition that also asks `probe` at every check, after the cancel flag and before the
  // deadline: a caller's own budget, or a test counting the checks a plan makes and stopping it
  // at the n-th. Copies share the probe; it must be thread-safe when copies cross threads.
  static StopCondition withProbe(std::function<Reason()> probe) {
    StopCondition c;
    c.m_probe = std::make_shared<const std::function<Reason()>>(std::move(probe));
    return c;
  }

  // Safe to call from any thread.
  void cancel() const { m_cancelled->store(true, std::memory_order_relaxed); }

  Reason reason() const {
    if (m_cancelled->load(std::memory_order_relaxed)) return Reason::Cancelled;
    if (m_probe)
      if (const Reason r = (*m_probe)(); r != Reason::None) return r;
    if (m_deadline && Clock::now() >= *m_deadline) return Reason::Timeout;
    return Reason::None;
  }
  bool shouldStop() const { return reason() != Reason::None; }

  // The observer is this copy's (not shared with copies made before); empty: none.
  using ProgressObserver = std::function<void(const PlanProgress&)>;
  void setProgressObserver(ProgressObserver observer) { m_progress = std::move(observer); }
  void reportProgress(const PlanProgress& progress) const {
    if (m_progress)
      m_progress(progress);
  }

 private:
  std::shared_ptr<std::atomic<bool>> m_cancelled;
  std::optional<Clock::time_point> m_deadline;
  std::shared_ptr<const std::function<Reason()>> m_probe;
  ProgressObserver m_progress;
};

}  // namespace bd
