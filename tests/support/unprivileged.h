// SPDX-License-Identifier: MIT
// For the tests of saving into a read-only folder: file permissions mean nothing to root, so when
// the tests run as root (CI containers do) this drops the effective user and group to nobody
// (65534) for its lifetime and restores root afterwards; as any other user it does nothing.
// Header-only: the planner, widget and command-line tests share it.
#pragma once

#include <sys/types.h>
#include <unistd.h>

namespace bd::test {

inline constexpr uid_t kNobody = 65534;

class Unprivileged {
 public:
  Unprivileged() : m_wasRoot(::geteuid() == 0) {
    if (m_wasRoot)
      m_dropped = ::setegid(kNobody) == 0 && ::seteuid(kNobody) == 0;
  }
  ~Unprivileged() {
    if (m_wasRoot) {
      (void)::seteuid(0);
      (void)::setegid(0);
    }
  }
  Unprivileged(const Unprivileged&) = delete;
  Unprivileged& operator=(const Unprivileged&) = delete;

  // False when running as root and the drop failed (then a read-only test must skip).
  bool ok() const { return !m_wasRoot || m_dropped; }

 private:
  bool m_wasRoot = false;
  bool m_dropped = false;
};

}  // namespace bd::test
