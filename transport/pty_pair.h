// SPDX-License-Identifier: MIT
// A pseudo-terminal pair (openpty()): the master's file descriptor and the slave's path, which a
// QSerialPort opens like a real serial device. Closing the master makes the device vanish.
#pragma once

#include <QByteArray>
#include <QString>

namespace bd {

class PtyPair {
 public:
  PtyPair() = default;
  ~PtyPair();
  PtyPair(const PtyPair&) = delete;
  PtyPair& operator=(const PtyPair&) = delete;

  // Makes a new pair in raw mode (no echo, no line discipline); false with error() on failure.
  bool open();
  // Closes the master and the slave descriptor this object keeps: a port on the slave path then
  // reads an error (hang-up), as when a USB cable is pulled.
  void close();
  bool isOpen() const { return m_master >= 0; }

  int masterFd() const { return m_master; }
  const QString& slavePath() const { return m_slavePath; }
  const QString& error() const { return m_error; }

  // Non-blocking access to the master side (what the "other end of the cable" writes and reads).
  qint64 writeMaster(const QByteArray& bytes);
  QByteArray readMaster();  // whatever is available now, possibly empty

 private:
  int m_master = -1;
  int m_slave = -1;
  QString m_slavePath;
  QString m_error;
};

}  // namespace bd
