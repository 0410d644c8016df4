// SPDX-License-Identifier: MIT
#include "widgets/planning/plan_summary.h"

#include <QCoreApplication>

#include "planner/core/input_error.h"
#include "planner/core/robot_footprint.h"

namespace bd {

namespace {

QString point(Point2 p) {
  return QStringLiteral("(%L1, %L2)").arg(p.x, 0, 'f', 1).arg(p.y, 0, 'f', 1);
}

// The headline in the language of the moment. The planner's own sentence (English, Result::message)
// follows it only when the headline is English too; translated, the window shows it as a tooltip.
QString withReason(const char* source, const Result& result) {
  const QString head = QCoreApplication::translate("PlanSummary", source);
  if (result.message.empty() || head != QLatin1String(source))
    return head;
  return head + QStringLiteral(": ") + QString::fromStdString(result.message);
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
  return QCoreApplication::translate("PlanSummary", "; clearance %L1 m at %2, wanted %L3 m: %4")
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
      return withReason(QT_TRANSLATE_NOOP("PlanSummary", "No path"), result);
    case PlanStatus::StartInvalid:
      return QCoreApplication::translate("PlanSummary", "Start %1 %2")
          .arg(where(problem, problem.start), point(problem.start));
    case PlanStatus::GoalInvalid:
      return QCoreApplication::translate("PlanSummary", "Goal %1 %2")
          .arg(where(problem, problem.goal), point(problem.goal));
    case PlanStatus::LocalMinimum:
      return result.trap ? QCoreApplication::translate("PlanSummary", "Trapped at %1")
                               .arg(point(*result.trap))
                         : withReason(QT_TRANSLATE_NOOP("PlanSummary", "Trapped"), result);
    case PlanStatus::TooNarrow:
      return result.narrowest
                 ? QCoreApplication::translate("PlanSummary",
                                               "Too narrow for the robot: the passage at %1 is "
                                               "%L2 m wide, the robot needs %L3 m")
                       .arg(point(result.narrowest->where))
                       .arg(result.narrowest->widthPx *
                                (problem.map ? problem.map->resolution() : 0.0),
                            0, 'f', 3)
                       .arg(neededWidthMetres(response), 0, 'f', 3)
                 : withReason(QT_TRANSLATE_NOOP("PlanSummary", "Too narrow"), result);
    case PlanStatus::Timeout:
      return withReason(QT_TRANSLATE_NOOP("PlanSummary", "Timed out"), result);
    case PlanStatus::Cancelled:
      return QCoreApplication::translate("PlanSummary", "Cancelled");
    case PlanStatus::InvalidParameters:
      return withReason(QT_TRANSLATE_NOOP("PlanSummary", "Invalid parameters"), result);
  }
  return QString::fromLatin1(toString(result.status));
}

QString statusText(const PlanResponse& response) {
  const Result& result = response.result;
  if (!result.ok())
    return failureText(response);
  const double px = pathLength(result.path);
  const double resolution = response.problem.map ? response.problem.map->resolution() : 0.0;
  const double ms = result.totalMs > 0 ? result.totalMs : response.wallMs;
  const QString text = QCoreApplication::translate("PlanSummary", "%L1 px (%L2 m) in %L3 ms")
                           .arg(px, 0, 'f', 1)
                           .arg(px * resolution, 0, 'f', 2)
                           .arg(ms, 0, 'f', 2);
  return text + clearanceText(result, resolution);
}

double neededWidthMetres(const PlanResponse& response) {
  if (response.result.status != PlanStatus::TooNarrow)
    return 0.0;
  try {
    return 2.0 * robotFootprint(response.problem.parameters).radius;
  } catch (const InputError&) {
    return 0.0;
  }
}

QString shortStatusText(const PlanResponse& response) {
  const Result& result = response.result;
  switch (result.status) {
    case PlanStatus::Success: {
      const double resolution = response.problem.map ? response.problem.map->resolution() : 0.0;
      const double ms = result.totalMs > 0 ? result.totalMs : response.wallMs;
      QString text = QCoreApplication::translate("PlanSummary", "%L1 m in %L2 ms")
                         .arg(pathLength(result.path) * resolution, 0, 'f', 2)
                         .arg(ms, 0, 'f', ms < 100 ? 2 : 0);
      const auto met = result.diagnostics.find("clearance_met");
      if (met != result.diagnostics.end() && met->second == 0.0)
        text += QCoreApplication::translate("PlanSummary", ", clearance not met");
      return text;
    }
    case PlanStatus::NoPath:
      return QCoreApplication::translate("PlanSummary", "No path");
    case PlanStatus::LocalMinimum:
      if (result.trap)
        break;  // "Trapped at (41.5, 17.2)"
      return QCoreApplication::translate("PlanSummary", "Trapped");
    case PlanStatus::TooNarrow:
      return neededWidthMetres(response) > 0.0
                 ? QCoreApplication::translate("PlanSummary", "Too narrow: needs %L1 m")
                       .arg(neededWidthMetres(response), 0, 'f', 3)
                 : QCoreApplication::translate("PlanSummary", "Too narrow");
    case PlanStatus::Timeout:
      return QCoreApplication::translate("PlanSummary", "Timed out");
    case PlanStatus::InvalidParameters:
      return QCoreApplication::translate("PlanSummary", "Invalid parameters");
    case PlanStatus::StartInvalid:
    case PlanStatus::GoalInvalid:
    case PlanStatus::Cancelled:
      break;  // already short: "Start in obstacle (3.5, 4.5)"
  }
  return failureText(response);
}

}  // namespace bd
