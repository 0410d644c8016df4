// SPDX-License-Identifier: MIT
// PtyMasterTransport: socket notifiers on a pseudo-terminal master.
#include "transport/pty_master_transport.h"

namespace bd {

PtyMasterTransport::PtyMasterTransport(QObject* parent) : Transport(parent) {}

PtyMasterTransport::~PtyMasterTransport() { close(); }

bool PtyMasterTransport::open() {
  close();
  if (!m_pty.open()) {
    emit errorOccurred(m_pty.error());
    return false;
  }
  m_readNotifier = new QSocketNotifier(m_pty.masterFd(), QSocketNotifier::Read, this);
  connect(m_readNotifier, &QSocketNotifier::activated, this, &PtyMasterTransport::onReadable);
  m_writeNotifier = new QSocketNotifier(m_pty.masterFd(), QSocketNotifier::Write, this);
  m_writeNotifier->setEnabled(false);
  connect(m_writeNotifier, &QSocketNotifier::activated, this, &PtyMasterTransport::flush);
  setState(State::Open);
  return true;
}

void PtyMasterTransport::close() {
  // The notifiers go before the descriptor they watch.
  delete m_readNotifier;
  delete m_writeNotifier;
  m_readNotifier = m_writeNotifier = nullptr;
  m_pending.clear();
  m_pty.close();
  setState(State::Closed);
}

bool PtyMasterTransport::write(const QByteArray& bytes) {
  if (state() != State::Open) {
    emit errorOccurred(QStringLiteral("pty: not open"));
    return false;
  }
  m_pending.append(bytes);
  flush();
  return true;
}

QString PtyMasterTransport::description() const {
  return QStringLiteral("pty master of %1").arg(m_pty.slavePath());
}

void PtyMasterTransport::onReadable() {
  const QByteArray bytes = m_pty.readMaster();
  if (bytes.isEmpty())
    return;
  countIn(bytes.size());
  emit bytesReceived(bytes);
}

void PtyMasterTransport::flush() {
  const qint64 written = m_pty.writeMaster(m_pending);
  if (written > 0) {
    countOut(written);
    m_pending.remove(0, written);
  }
  if (m_writeNotifier)
    m_writeNotifier->setEnabled(!m_pending.isEmpty());
}

}  // namespace bd
