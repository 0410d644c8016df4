// SPDX-License-Identifier: MIT
#include "widgets/planning/plan_summary.h"

#include <QCoreApplication>

namespace bd {

namespace {

QString point(Point2 p) {
  return QStringLiteral("(%1, %2)").arg(p.x, 0, 'f', 1).arg(p.y, 0, 'f', 1);
}

QString withReason(const QString& head, const Result& result) {
  return result.message.empty()
             ? head
             : head + QStringLiteral(": ") + QString::fromStdString(result.message);
}

QString where(const Problem& problem, Point2 p) {
  if (!problem.map)
    return QCoreApplication::translate("PlanSummary", "invalid");
  return problem.map->contains(p) ? QCoreApplication::translate("PlanSummary", "in obstacle")
                                  : QCoreApplication::translate("PlanSummary", "outside the map");
}

// "; clearance 0.38 m at (71.6, 24.9), wanted 0.35 m: met" when the planner measured it.
QString clearanceText(const Result& result, double resolution) {
  const auto& d = result.diagnostics;
  if (!d.count("min_clearance_px") || !d.count("wanted_clearance_px"))
    return {};
  const bool met = d.at("clearance_met") != 0.0;
  return QCoreApplication::translate("PlanSummary", "; clearance %1 m at %2, wanted %3 m: %4")
      .arg(d.at("min_clearance_px") * resolution, 0, 'f', 3)
      .arg(point({d.at("min_clearance_x"), d.at("min_clearance_y")}))
      .arg(d.at("wanted_clearance_px") * resolution, 0, 'f', 3)
      .arg(met ? QCoreApplication::translate("PlanSummary", "met")
               : QCoreApplication::translate("PlanSummary", "not met"));
}

}  // namespace

QString failureText(const PlanResponse& response) {
  const Result& result = response.result;
  const Problem& problem = response.problem;
  switch (result.status) {
    case PlanStatus::Success:
      return {};
    case PlanStatus::NoPath:
      return withReason(QCoreApplication::translate("PlanSummary", "No path"), result);
    case PlanStatus::StartInvalid:
      return QCoreApplication::translate("PlanSummary", "Start %1 %2")
          .arg(where(problem, problem.start), point(problem.start));
    case PlanStatus::GoalInvalid:
      return QCoreApplication::translate("PlanSummary", "Goal %1 %2")
          .arg(where(problem, problem.goal), point(problem.goal));
    case PlanStatus::LocalMinimum:
      return result.trap
                 ? QCoreApplication::translate("PlanSummary", "Trapped at %1")
                       .arg(point(*result.trap))
                 : withReason(QCoreApplication::translate("PlanSummary", "Trapped"), result);
    case PlanStatus::TooNarrow:
      return result.narrowest
                 ? QCoreApplication::translate("PlanSummary",
                                               "Too narrow for the robot: the passage at %1 is "
                                               "%2 m wide")
                       .arg(point(result.narrowest->where))
                       .arg(result.narrowest->widthPx *
                                (problem.map ? problem.map->resolution() : 0.0),
                            0, 'f', 3)
                 : withReason(QCoreApplication::translate("PlanSummary", "Too narrow"), result);
    case PlanStatus::Timeout:
      return withReason(QCoreApplication::translate("PlanSummary", "Timed out"), result);
    case PlanStatus::Cancelled:
      return QCoreApplication::translate("PlanSummary", "Cancelled");
    case PlanStatus::InvalidParameters:
      return withReason(QCoreApplication::translate("PlanSummary", "Invalid parameters"), result);
  }
  return withReason(QString::fromLatin1(toString(result.status)), result);
}

QString statusText(const PlanResponse& response) {
  const Result& result = response.result;
  if (!result.ok())
    return failureText(response);
  const double px = pathLength(result.path);
  const double resolution = response.problem.map ? response.problem.map->resolution() : 0.0;
  const double ms = result.totalMs > 0 ? result.totalMs : response.wallMs;
  const QString text = QCoreApplication::translate("PlanSummary", "%1 px (%2 m) in %3 ms")
                           .arg(px, 0, 'f', 1)
                           .arg(px * resolution, 0, 'f', 2)
                           .arg(ms, 0, 'f', 2);
  return text + clearanceText(result, resolution);
}

}  // namespace bd
