// SPDX-License-Identifier: MIT
#include "transport/vehicle_link.h"

#include <algorithm>

#include <span>

namespace bd {

namespace {

constexpr int kTickMs = 10;  // the physics runs at 100 Hz of simulated time in any case
constexpr std::uint8_t kVehicleLinkId = 0;  // the signature's link id: the vehicle's one link

}  // namespace

VehicleLink::VehicleLink(mav::VehicleOptions options, std::unique_ptr<Transport> transport,
                         QObject* parent)
    : QObject(parent),
      m_vehicle(options),
      m_transport(std::move(transport)),
      m_encoder(options.system, options.component) {
  m_transport->setParent(nullptr);  // owned here, deleted before the QObject children
  connect(m_transport.get(), &Transport::bytesReceived, this, &VehicleLink::onBytes);
  connect(m_transport.get(), &Transport::errorOccurred, this, &VehicleLink::errorOccurred);
  m_tick.setInterval(kTickMs);
  m_tick.setTimerType(Qt::PreciseTimer);
  connect(&m_tick, &QTimer::timeout, this, &VehicleLink::onTick);
}

VehicleLink::~VehicleLink() = default;

void VehicleLink::setSigning(const std::optional<mav::SigningKey>& key,
                             const std::string& clockFile) {
  std::unique_ptr<mav::SigningClock> clock;
  if (key && clockFile.empty())
    clock = std::make_unique<mav::SigningClock>(&mav::wallSigningTime);
  else if (key)
    clock = std::make_unique<mav::SigningClock>(&mav::wallSigningTime, clockFile);
  if (key)
    m_encoder.setSigning(*key, kVehicleLinkId, clock.get());
  else
    m_encoder.clearSigning();
  m_decoder.setVerification(key, clock.get());
  m_signingClock = std::move(clock);
  m_signingClockFile = clockFile;
}

// SETUP_SIGNING: sign with its key from the next frame on (the answer to the station included),
// or stop signing for the all-zero key. The clock starts at the station's initial timestamp.
void VehicleLink::applySigningSetup(const mav::SetupSigning& setup) {
  const bool off = mav::turnsSigningOff(setup);
  if (off) {
    setSigning(std::nullopt);
    return;
  }
  setSigning(mav::SigningKey(setup.secretKey), m_signingClockFile);
  if (m_signingClock)
    m_signingClock->observe(setup.initialTimestamp);
}

bool VehicleLink::start() {
  if (!m_transport->open())
    return false;
  m_clock.start();
  m_tick.start();
  onTick();  // the first heartbeat at once
  return true;
}

void VehicleLink::onBytes(const QByteArray& bytes) {
  const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.constData());
  for (const mav::Frame& frame :
       m_decoder.push(std::span(data, static_cast<std::size_t>(bytes.size())))) {
    if (const auto message = mav::decodeMessage(frame))
      m_vehicle.handle(*message, frame.sysid, frame.compid, now());
  }
  if (const std::optional<mav::SetupSigning> setup = m_vehicle.takeSigningSetup())
    applySigningSetup(*setup);
  flush();
}

void VehicleLink::onTick() {
  m_vehicle.tick(now());
  flush();
}

void VehicleLink::flush() {
  std::vector<std::uint8_t> out;
  for (const mav::Message& m : m_vehicle.takeOutbox())
    m_encoder.encode(m, out);
  // A closed or lost transport drops them, as a serial line with nobody listening would; so does
  // a TCP listener with no client connected.
  if (!out.empty() && m_transport->canWrite())
    m_transport->write(
        QByteArray(reinterpret_cast<const char*>(out.data()), static_cast<qsizetype>(out.size())));
  for (const mav::VehicleEvent& e : m_vehicle.takeEvents()) {
    emit eventOccurred(static_cast<int>(e.kind), e.seq, QString::fromStdString(e.text));
    if (e.kind == mav::VehicleEvent::Kind::MissionAccepted)
      emit missionAccepted(m_vehicle.mission());
  }
}

}  // namespace bd
