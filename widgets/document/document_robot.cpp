// SPDX-License-Identifier: MIT
#include "widgets/document/document_robot.h"

#include <QCoreApplication>

#include "planner/registry/planner_registry.h"
#include "planner/tracking/robot_profile.h"
#include "planner/core/input_error.h"
#include "planner/core/robot_footprint.h"
#include "widgets/document/map_document.h"

namespace bd {

DocumentRobot robotOf(const ParameterSpecs& specs, const ParameterSet& parameters) {
  DocumentRobot robot;
  RobotFootprint footprint;
  try {
    footprint = robotFootprint(parameters);
  } catch (const InputError&) {  // a malformed number reads as none, as before
  }
  robot.radius = findSpec(specs, "robot-radius") ? footprint.radius : 0.0;
  robot.clearance = findSpec(specs, "clearance") ? footprint.clearance : 0.0;
  robot.kind = robot.radius == 0.0 && robot.clearance == 0.0 ? DocumentRobot::Kind::Point
                                                             : DocumentRobot::Kind::Custom;
  const bool hasClearance = findSpec(specs, "clearance") != nullptr;
  for (const auto& name : robotProfileNames()) {
    const RobotProfile p = *findRobotProfile(name);
    if (robot.radius == p.footprintRadius && (!hasClearance || robot.clearance == p.clearance)) {
      robot.kind = DocumentRobot::Kind::Profile;
      robot.profile = name;
    }
  }
  return robot;
}

DocumentRobot documentRobot(const MapDocument& document) {
  ParameterSpecs specs;
  if (auto planner = makePlanner(document.plannerName()))
    specs = planner->parameters();
  return robotOf(specs, document.parameters());
}

QString robotKey(const DocumentRobot& robot) {
  switch (robot.kind) {
    case DocumentRobot::Kind::Point:
      return QStringLiteral("point");
    case DocumentRobot::Kind::Profile:
      return QString::fromStdString(robot.profile);
    case DocumentRobot::Kind::Custom:
      break;
  }
  return QStringLiteral("custom");
}

QString robotDisplayName(const DocumentRobot& robot) {
  switch (robot.kind) {
    case DocumentRobot::Kind::Point:
      return QCoreApplication::translate("DocumentRobot", "Point robot (the paper)");
    case DocumentRobot::Kind::Profile:
      return robot.profile == "p3dx" ? QCoreApplication::translate("DocumentRobot", "Pioneer 3-DX")
                                     : QString::fromStdString(robot.profile);
    case DocumentRobot::Kind::Custom:
      break;
  }
  return QCoreApplication::translate("DocumentRobot", "Custom");
}

QString describeRobot(const DocumentRobot& robot) {
  if (robot.kind == DocumentRobot::Kind::Point)
    return robotDisplayName(robot);
  QString text = QCoreApplication::translate("DocumentRobot", "%1, radius %2 m")
                     .arg(robotDisplayName(robot))
                     .arg(robot.radius, 0, 'f', 2);
  if (robot.clearance > 0.0)
    text += QCoreApplication::translate("DocumentRobot", ", clearance %1 m")
                .arg(robot.clearance, 0, 'f', 2);
  return text;
}

}  // namespace bd
