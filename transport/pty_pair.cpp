// SPDX-License-Identifier: MIT
// PtyPair: openpty() in raw mode with a non-blocking master.
#include "transport/pty_pair.h"

#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace bd {

PtyPair::~PtyPair() { close(); }

bool PtyPair::open() {
  close();
  char name[256] = {};
  termios raw{};
  cfmakeraw(&raw);
  if (::openpty(&m_master, &m_slave, name, &raw, nullptr) != 0) {
    m_error = QStringLiteral("openpty: %1").arg(QString::fromLocal8Bit(std::strerror(errno)));
    m_master = m_slave = -1;
    return false;
  }
  // The slave descriptor stays open here so that the master never reads a hang-up while no port
  // has the slave open (between a close and a reopen).
  ::fcntl(m_master, F_SETFL, ::fcntl(m_master, F_GETFL) | O_NONBLOCK);
  ::fcntl(m_master, F_SETFD, FD_CLOEXEC);
  ::fcntl(m_slave, F_SETFD, FD_CLOEXEC);
  m_slavePath = QString::fromLocal8Bit(name);
  m_error.clear();
  return true;
}

void PtyPair::close() {
  if (m_master >= 0)
    ::close(m_master);
  if (m_slave >= 0)
    ::close(m_slave);
  m_master = m_slave = -1;
}

qint64 PtyPair::writeMaster(const QByteArray& bytes) {
  if (m_master < 0)
    return -1;
  qint64 total = 0;
  while (total < bytes.size()) {
    const ssize_t n = ::write(m_master, bytes.constData() + total, bytes.size() - total);
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0)
      break;  // EAGAIN: the slave's input queue is full; the caller keeps the rest
    total += n;
  }
  return total;
}

QByteArray PtyPair::readMaster() {
  QByteArray bytes;
  if (m_master < 0)
    return bytes;
  char chunk[4096];
  for (;;) {
    const ssize_t n = ::read(m_master, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0)
      break;
    bytes.append(chunk, n);
  }
  return bytes;
}

}  // namespace bd
