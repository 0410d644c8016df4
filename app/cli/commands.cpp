// SPDX-License-Identifier: MIT
#include "app/cli/commands.h"

#include "app/cli/bench_command.h"
#include "app/cli/key_command.h"
#include "app/cli/map_command.h"
#include "app/cli/plan_command.h"
#include "app/cli/send_command.h"
#include "app/cli/track_command.h"

namespace bd::cli {

int runBulldoze(const QStringList& arguments);  // bulldoze_command.cpp

const std::vector<Command>& commands() {
  static const std::vector<Command> table = {
      {"bulldoze", "backfill a map's local-minimum blocks and write the trace", runBulldoze},
      {"bench", "reproduce the paper's comparisons and benchmark the planners", &runBench},
      {"track", "follow a path with a simulated P3-DX (Kanayama controller), report the errors",
       &runTrack},
      {"map", "show a map file; inflate it; save it as ROS YAML or a scenario", &runMapCommand},
      {"plan", "plan a path (Bulldozer or a baseline) and write it as CSV", &runPlanCommand},
      {"send", "upload a path to a robot as a MAVLink mission (serial port, UDP or TCP)", &runSend},
      {"key", "make a MAVLink 2 signing key file for the robot link (key new FILE)", &runKey},
  };
  return table;
}

}  // namespace bd::cli
