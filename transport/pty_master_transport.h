// SPDX-License-Identifier: MIT
// The far end of a pseudo-terminal "cable" as a Transport: owns a PtyPair and reads and writes its
// master; a serial port opens slavePath(). close() pulls the cable (the device vanishes), open()
// plugs in a new one (a new slave path).
#pragma once

#include <QSocketNotifier>

#include "transport/pty_pair.h"
#include "transport/transport.h"

namespace bd {

class PtyMasterTransport : public Transport {
  Q_OBJECT
 public:
  explicit PtyMasterTransport(QObject* parent = nullptr);
  ~PtyMasterTransport() override;

  bool open() override;  // a new pair each time
  void close() override;
  bool write(const QByteArray& bytes) override;  // buffers what the slave's queue cannot take yet
  QString description() const override;

  QString slavePath() const { return m_pty.slavePath(); }
  const PtyPair& pty() const { return m_pty; }

 private:
  void onReadable();
  void flush();

  PtyPair m_pty;
  QSocketNotifier* m_readNotifier = nullptr;
  QSocketNotifier* m_writeNotifier = nullptr;
  QByteArray m_pending;
};

}  // namespace bd
