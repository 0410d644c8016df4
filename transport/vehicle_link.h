// SPDX-License-Identifier: MIT
// The robot simulator's side of the link (`bulldozer-robot-sim`): a Transport, the MAVLink 2
// codec and a SimulatedVehicle ticked every 10 ms on a monotonic clock. Frames in -> messages ->
// the vehicle; the vehicle's messages -> frames out; its events as signals.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/link/frame_codec.h"
#include "planner/vehicle_sim/simulated_vehicle.h"
#include "transport/transport.h"

namespace bd {

class VehicleLink : public QObject {
  Q_OBJECT
 public:
  // Takes the transport (not yet open). Throws InputError for bad vehicle options.
  VehicleLink(mav::VehicleOptions options, std::unique_ptr<Transport> transport,
              QObject* parent = nullptr);
  ~VehicleLink() override;

  // MAVLink 2 signing (PROTOCOL.md, "Security"), before start(): with a key, every frame sent is
  // signed and only frames signed with it reach the vehicle (RADIO_STATUS excepted); without one
  // (the default), signed frames are dropped. `clockFile`: the signing clock's state file (empty:
  // in memory only); InputError when it cannot be read or written.
  void setSigning(const std::optional<mav::SigningKey>& key, const std::string& clockFile = {});

  // Opens the transport and starts the 10 ms tick; false when the transport cannot be opened
  // (errorOccurred said why).
  bool start();

  const mav::SimulatedVehicle& vehicle() const { return m_vehicle; }
  Transport& transport() { return *m_transport; }
  const mav::DecoderStats& decoderStats() const { return m_decoder.stats(); }

 signals:
  // One per vehicle event, in order (VehicleEvent::text is a one-line description).
  void eventOccurred(int kind, int seq, const QString& text);
  // After every accepted upload (or clear), the mission now stored.
  void missionAccepted(const std::vector<bd::mav::MissionItemInt>& mission);
  void errorOccurred(const QString& message);

 private:
  mav::Millis now() const { return m_clock.elapsed(); }
  void onBytes(const QByteArray& bytes);
  void applySigningSetup(const mav::SetupSigning& setup);
  void onTick();
  void flush();

  mav::SimulatedVehicle m_vehicle;
  std::unique_ptr<Transport> m_transport;
  mav::FrameDecoder m_decoder;
  mav::FrameEncoder m_encoder;
  std::unique_ptr<mav::SigningClock> m_signingClock;  // shared by the encoder and the decoder
  std::string m_signingClockFile;
  QElapsedTimer m_clock;
  QTimer m_tick;
};

}  // namespace bd
