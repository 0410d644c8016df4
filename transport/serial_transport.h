// SPDX-License-Identifier: MIT
// A serial port as a Transport (QSerialPort, 8N1, no flow control): a device that vanishes is
// reported as Lost, polled every 500 ms and reopened when it is back. Also the port list for GUIs.
#pragma once

#include <QList>
#include <QSerialPort>
#include <QString>
#include <QTimer>

#include "transport/transport.h"

namespace bd {

struct SerialPortEntry {
  QString name;         // "ttyUSB0"
  QString path;         // "/dev/ttyUSB0", what LinkConfig::device takes
  QString description;  // "FT232R USB UART (FTDI)", may be empty
};

// The serial ports the system knows now (QSerialPortInfo::availablePorts()), sorted by path.
QList<SerialPortEntry> listAvailablePorts();

class SerialTransport : public Transport {
  Q_OBJECT
 public:
  explicit SerialTransport(QString device, int baud = 115200, QObject* parent = nullptr);
  ~SerialTransport() override;

  bool open() override;
  void close() override;
  bool write(const QByteArray& bytes) override;
  QString description() const override;

  // Takes effect at once when open (and on every reopen).
  void setBaud(int baud);
  int baud() const { return m_baud; }
  const QString& device() const { return m_device; }
  // How often a Lost device is looked for (default 500 ms).
  void setReconnectInterval(int ms);

 private:
  bool openPort();
  void onReadyRead();
  void onError(QSerialPort::SerialPortError error);
  void lose(const QString& why);
  void tryReconnect();

  QString m_device;
  int m_baud;
  QSerialPort* m_port;
  QTimer* m_reconnectTimer;  // a child, so that moveToThread takes it along
};

}  // namespace bd
