// SPDX-License-Identifier: MIT
// The Transport base (state and counters) and the factory from a LinkConfig.
#include "transport/transport.h"

#include "transport/serial_transport.h"
#include "transport/tcp_transport.h"
#include "transport/udp_transport.h"

namespace bd {

Transport::Transport(QObject* parent) : QObject(parent) {}

Transport::~Transport() = default;

void Transport::setState(State state) {
  if (state == m_state)
    return;
  m_state = state;
  emit stateChanged(state);
}

const char* stateName(Transport::State state) {
  switch (state) {
    case Transport::State::Closed:
      return "Closed";
    case Transport::State::Open:
      return "Open";
    case Transport::State::Lost:
      return "Lost";
  }
  return "?";
}

std::unique_ptr<Transport> makeTransport(const LinkConfig& config, QObject* parent) {
  switch (config.kind) {
    case LinkConfig::Kind::Serial:
      break;
    case LinkConfig::Kind::Udp:
      return std::make_unique<UdpTransport>(UdpTransport::Role::Listen, config.host, config.port,
                                            parent);
    case LinkConfig::Kind::Tcp:
      return std::make_unique<TcpTransport>(TcpTransport::Role::Client, config.host, config.port,
                                            parent);
  }
  return std::make_unique<SerialTransport>(config.device, config.baud, parent);
}

}  // namespace bd
