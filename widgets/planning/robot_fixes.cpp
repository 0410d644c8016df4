// SPDX-License-Identifier: MIT
#include "widgets/planning/robot_fixes.h"

#include <QCoreApplication>
#include <QLocale>
#include <cmath>

#include "planner/tracking/robot_profile.h"
#include "widgets/document/document_robot.h"

namespace bd {

namespace {

// The translators' context of this file's texts (lupdate reads the macro's argument; a tr() of a
// free function would file them under the namespace).
struct Text {
  Q_DECLARE_TR_FUNCTIONS(RobotFixes)
};

}  // namespace

double radiusThatPasses(double widthMetres, double resolution) {
  const double radius = (widthMetres - resolution) / 2.0;
  return radius > 0.0 ? std::floor(radius * 100.0 + 1e-9) / 100.0 : 0.0;
}

std::vector<RobotFix> tooNarrowFixes(const PlanResponse& response, const ParameterSpecs& specs,
                                     const ParameterSet& parameters) {
  const Result& result = response.result;
  if (result.status != PlanStatus::TooNarrow || !result.narrowest || !response.problem.map ||
      !findSpec(specs, "robot-radius"))
    return {};
  std::vector<RobotFix> fixes;
  RobotFix point;
  point.parameters = parameters;
  applyRobot(RobotProfile{}, specs, point.parameters);  // radius and clearance 0
  point.label = Text::tr("Robot: Point");
  fixes.push_back(std::move(point));
  const double resolution = response.problem.map->resolution();
  const double radius = radiusThatPasses(result.narrowest->widthPx * resolution, resolution);
  if (radius > 0.0) {
    RobotFix smaller;
    smaller.parameters = parameters;
    smaller.parameters.set("robot-radius", QString::number(radius, 'f', 2).toStdString());
    const QString metres = QLocale().toString(radius, 'f', 2);
    smaller.label = Text::tr("Smaller robot: radius %1 m").arg(metres);
    fixes.push_back(std::move(smaller));
  }
  return fixes;
}

}  // namespace bd
