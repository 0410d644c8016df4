// SPDX-License-Identifier: MIT
#include "widgets/export/path_export.h"

#include "planner/link/plan_files.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <cmath>

namespace bd {

namespace {

struct Pose {
  double x, y, qz, qw;
};

// World poses; the yaw of pose i points to pose i + 1 (the last keeps the previous yaw).
std::vector<Pose> worldPoses(const Path& path, const OccupancyGrid& map) {
  std::vector<Pose> poses;
  double yaw = 0.0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Point2 w = map.toWorld(path[i]);
    if (i + 1 < path.size()) {
      const Point2 n = map.toWorld(path[i + 1]);
      if (distance(w, n) > 0)
        yaw = std::atan2(n.y - w.y, n.x - w.x);
    }
    poses.push_back({w.x, w.y, std::sin(yaw / 2), std::cos(yaw / 2)});
  }
  return poses;
}

QString number(double v) {
  return QString::number(v, 'g', 12);
}

}  // namespace

QByteArray pathToCsv(const Path& path) {
  QByteArray out = "x,y\n";
  for (const Point2& p : path)
    out += (number(p.x) + ',' + number(p.y) + '\n').toUtf8();
  return out;
}

QByteArray pathToNavJson(const Path& path, const OccupancyGrid& map, const QString& frameId) {
  QJsonArray poses;
  for (const Pose& p : worldPoses(path, map)) {
    QJsonObject position{{"x", p.x}, {"y", p.y}, {"z", 0.0}};
    QJsonObject orientation{{"x", 0.0}, {"y", 0.0}, {"z", p.qz}, {"w", p.qw}};
    QJsonObject header{{"frame_id", frameId}};
    poses.append(
        QJsonObject{{"header", header},
                    {"pose", QJsonObject{{"position", position}, {"orientation", orientation}}}});
  }
  QJsonObject root{{"header", QJsonObject{{"frame_id", frameId}}}, {"poses", poses}};
  return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

QByteArray pathToNavYaml(const Path& path, const OccupancyGrid& map, const QString& frameId) {
  QString out = QStringLiteral("header:\n  frame_id: %1\nposes:\n").arg(frameId);
  const auto poses = worldPoses(path, map);
  if (poses.empty())
    out = QStringLiteral("header:\n  frame_id: %1\nposes: []\n").arg(frameId);
  for (const Pose& p : poses) {
    out += QStringLiteral("  - header:\n      frame_id: %1\n    pose:\n").arg(frameId);
    out += QStringLiteral("      position: {x: %1, y: %2, z: 0.0}\n").arg(number(p.x), number(p.y));
    out += QStringLiteral("      orientation: {x: 0.0, y: 0.0, z: %1, w: %2}\n")
               .arg(number(p.qz), number(p.qw));
  }
  return out.toUtf8();
}

namespace {

// A QGroundControl plan or a Mission Planner waypoint file: latitude / longitude through the
// map's datum (planner/link/plan_files.h).
QString writeMissionFile(const QString& file, const Path& path, const OccupancyGrid& map) {
  if (!map.datum())
    return QCoreApplication::translate(
        "PathExport",
        "a mission file is in latitude / longitude: give the map its geodetic datum first (Edit > "
        "Geodetic Datum...)");
  std::vector<Point2> world;
  for (const Point2& p : path)
    world.push_back(map.toWorld(p));
  try {
    if (QFileInfo(file).suffix().toLower() == QLatin1String("plan"))
      mav::writeQgcPlan(file.toStdString(), world, *map.datum(), mav::Autopilot::Generic);
    else
      mav::writeWaypointFile(file.toStdString(), world, *map.datum());
  } catch (const std::exception& e) {
    return QString::fromUtf8(e.what());
  }
  return {};
}

}  // namespace

QString writePathFile(const QString& file, const Path& path, const OccupancyGrid& map) {
  const QString suffix = QFileInfo(file).suffix().toLower();
  QByteArray content;
  if (suffix == QLatin1String("csv"))
    content = pathToCsv(path);
  else if (suffix == QLatin1String("json"))
    content = pathToNavJson(path, map);
  else if (suffix == QLatin1String("yaml") || suffix == QLatin1String("yml"))
    content = pathToNavYaml(path, map);
  else if (suffix == QLatin1String("plan") || suffix == QLatin1String("waypoints"))
    return writeMissionFile(file, path, map);
  else
    return QCoreApplication::translate(
               "PathExport", "unknown path format '.%1' (use .csv, .json, .yaml, .plan or .waypoints)")
        .arg(suffix);
  QSaveFile out(file);
  if (!out.open(QIODevice::WriteOnly) || out.write(content) != content.size() || !out.commit())
    return out.errorString();
  return {};
}

}  // namespace bd
