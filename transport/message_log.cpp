// SPDX-License-Identifier: MIT
// describeMessage: a visitor over the message variant.
#include "transport/message_log.h"

#include "planner/link/mission_items.h"
#include "planner/link/mission_result_names.h"

namespace bd {
namespace {

QString q(const std::string& s) {
  return QString::fromStdString(s);
}

QString metres(double v) {
  return QString::number(v, 'f', 4);
}

const char* severityName(std::uint8_t severity) {
  static const char* const kNames[] = {"EMERGENCY", "ALERT",  "CRITICAL", "ERROR",
                                       "WARNING",   "NOTICE", "INFO",     "DEBUG"};
  return severity < 8 ? kNames[severity] : "?";
}

QString degE7(std::int32_t v) {
  return QString::number(v / 1e7, 'f', 7);
}

struct Describer {
  QString operator()(const mav::Heartbeat& m) const {
    return QStringLiteral("type=%1 status=%2").arg(m.type).arg(m.systemStatus);
  }
  QString operator()(const mav::Attitude& m) const {
    return QStringLiteral("yaw=%1").arg(m.yaw, 0, 'f', 3);
  }
  QString operator()(const mav::GlobalPositionInt& m) const {
    return QStringLiteral("lat=%1 lon=%2").arg(degE7(m.lat), degE7(m.lon));
  }
  QString operator()(const mav::LocalPositionNed& m) const {
    return QStringLiteral("n=%1 e=%2").arg(metres(m.x), metres(m.y));
  }
  QString operator()(const mav::MissionRequest& m) const {
    return QStringLiteral("seq=%1").arg(m.seq);
  }
  QString operator()(const mav::MissionCurrent& m) const {
    return QStringLiteral("seq=%1 total=%2").arg(m.seq).arg(m.total);
  }
  QString operator()(const mav::MissionRequestList&) const { return {}; }
  QString operator()(const mav::MissionCount& m) const {
    return QStringLiteral("count=%1").arg(m.count);
  }
  QString operator()(const mav::MissionClearAll&) const { return {}; }
  QString operator()(const mav::MissionItemReached& m) const {
    return QStringLiteral("seq=%1").arg(m.seq);
  }
  QString operator()(const mav::MissionAck& m) const { return q(mav::missionResultName(m.type)); }
  QString operator()(const mav::MissionRequestInt& m) const {
    return QStringLiteral("seq=%1").arg(m.seq);
  }
  QString operator()(const mav::MissionItemInt& m) const {
    if (mav::isGlobalFrame(m.frame))
      return QStringLiteral("seq=%1 cmd=%2 frame=%3 lat=%4 lon=%5")
          .arg(m.seq)
          .arg(m.command)
          .arg(m.frame)
          .arg(degE7(m.x), degE7(m.y));
    const Point2 p = mav::worldPointOf(m);
    return QStringLiteral("seq=%1 map x=%2 y=%3").arg(m.seq).arg(metres(p.x), metres(p.y));
  }
  QString operator()(const mav::CommandLong& m) const {
    return QStringLiteral("%1 p1=%2 p2=%3 confirmation=%4")
        .arg(q(mav::commandName(m.command)))
        .arg(m.param1)
        .arg(m.param2)
        .arg(m.confirmation);
  }
  QString operator()(const mav::CommandAck& m) const {
    return QStringLiteral("%1 %2").arg(q(mav::commandName(m.command)),
                                       q(mav::commandResultName(m.result)));
  }
  QString operator()(const mav::StatusText& m) const {
    return QStringLiteral("[%1] %2").arg(QLatin1String(severityName(m.severity)), q(m.text));
  }
  QString operator()(const mav::SetupSigning&) const { return QStringLiteral("(key not shown)"); }
  QString operator()(const mav::Odometry& m) const {
    return QStringLiteral("n=%1 e=%2").arg(metres(m.x), metres(m.y));
  }
};

}  // namespace

QString describeMessage(const mav::Message& message) {
  const QString name = QLatin1String(mav::messageName(message));
  const QString fields = std::visit(Describer{}, message);
  return fields.isEmpty() ? name : name + QLatin1Char(' ') + fields;
}

bool isPeriodicTelemetry(const mav::Message& message) {
  return std::holds_alternative<mav::Heartbeat>(message) ||
         std::holds_alternative<mav::Odometry>(message) ||
         std::holds_alternative<mav::LocalPositionNed>(message) ||
         std::holds_alternative<mav::GlobalPositionInt>(message) ||
         std::holds_alternative<mav::Attitude>(message) ||
         std::holds_alternative<mav::MissionCurrent>(message);
}

}  // namespace bd
