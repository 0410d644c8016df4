// SPDX-License-Identifier: MIT
#include "transport/link_api.h"

namespace bd {

const char* linkStateName(LinkState state) {
  switch (state) {
    case LinkState::Disconnected:
      return "Disconnected";
    case LinkState::Connecting:
      return "Connecting";
    case LinkState::WaitingForVehicle:
      return "WaitingForVehicle";
    case LinkState::Online:
      return "Online";
    case LinkState::Lost:
      return "Lost";
  }
  return "?";
}

void registerLinkMetaTypes() {
  qRegisterMetaType<bd::LinkConfig>("bd::LinkConfig");
  qRegisterMetaType<bd::LinkState>("bd::LinkState");
  qRegisterMetaType<bd::LinkStats>("bd::LinkStats");
  qRegisterMetaType<bd::VehicleInfo>("bd::VehicleInfo");
  qRegisterMetaType<bd::PathUpload>("bd::PathUpload");
  qRegisterMetaType<std::vector<bd::mav::MissionItemInt>>("std::vector<bd::mav::MissionItemInt>");
}

}  // namespace bd
