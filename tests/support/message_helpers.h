// SPDX-License-Identifier: MIT
// Small helpers for the link tests: look into the messages a state machine put in its outbox.
#pragma once

#include <gtest/gtest.h>

#include <vector>

#include "planner/link/messages.h"

namespace bd::mav::testing {

// The one message in `out`, which must be a T.
template <class T>
T single(const std::vector<Message>& out) {
  EXPECT_EQ(out.size(), 1u);
  if (out.size() != 1 || !std::holds_alternative<T>(out.front())) {
    ADD_FAILURE() << "expected exactly one message of the asked type";
    return T{};
  }
  return std::get<T>(out.front());
}

template <class T>
std::vector<T> allOf(const std::vector<Message>& out) {
  std::vector<T> found;
  for (const Message& m : out)
    if (const T* t = std::get_if<T>(&m))
      found.push_back(*t);
  return found;
}

// A COMMAND_LONG to the vehicle 1/1.
inline CommandLong commandTo(std::uint16_t id, float param1 = 0, float param2 = 0) {
  CommandLong c;
  c.targetSystem = 1;
  c.targetComponent = 1;
  c.command = id;
  c.param1 = param1;
  c.param2 = param2;
  return c;
}

inline std::vector<MissionItemInt> straightMission(int n) {
  std::vector<MissionItemInt> items(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    items[i].seq = static_cast<std::uint16_t>(i);
    items[i].x = 10000 * i;
    items[i].y = -5000 * i;
    items[i].current = i == 0;
    items[i].targetSystem = 1;
    items[i].targetComponent = 1;
  }
  return items;
}

inline MissionRequestInt requestFor(int seq) {
  MissionRequestInt r;
  r.targetSystem = 255;
  r.targetComponent = 190;
  r.seq = static_cast<std::uint16_t>(seq);
  return r;
}

inline MissionAck ackOf(std::uint8_t type, std::uint8_t system = 255,
                        std::uint8_t component = 190) {
  MissionAck a;
  a.targetSystem = system;
  a.targetComponent = component;
  a.type = type;
  return a;
}

}  // namespace bd::mav::testing
