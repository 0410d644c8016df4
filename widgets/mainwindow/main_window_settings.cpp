// SPDX-License-Identifier: MIT
// MainWindow: the settings it keeps between runs (QSettings): geometry and docks, recent files,
// live mode, the brush, the grids, and the planner with its parameters.
#include <QAction>
#include <QMenu>
#include <QSettings>

#include "planner/registry/planner_registry.h"
#include "widgets/canvas/map_canvas.h"
#include "widgets/document/map_document.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/planning/plan_session.h"
#include "widgets/tools/abstract_tool.h"

namespace bd {

void MainWindow::readSettings() {
  QSettings settings;
  restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
  restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
  m_lastDirectory = settings.value(QStringLiteral("files/lastDirectory")).toString();
  m_recentFiles = settings.value(QStringLiteral("files/recent")).toStringList();
  m_session->setLiveWanted(settings.value(QStringLiteral("plan/live"), true).toBool());
  setBrushSize(settings.value(QStringLiteral("tools/brushSize"), 1).toInt());
  // The planner and its parameters as last used; a scenario file brings its own.
  const std::string planner =
      settings.value(QStringLiteral("plan/planner")).toString().toStdString();
  if (!planner.empty()) {
    std::map<std::string, std::string> values;
    const QVariantMap stored = settings.value(QStringLiteral("plan/parameters")).toMap();
    for (auto it = stored.begin(); it != stored.end(); ++it)
      values[it.key().toStdString()] = it.value().toString().toStdString();
    if (auto p = makePlanner(planner); p && !validate(p->parameters(), ParameterSet(values)))
      m_document->applyParameters(planner, ParameterSet(values));
  }
  m_canvas->setPixelGridVisible(settings.value(QStringLiteral("view/pixelGrid"), true).toBool());
  m_canvas->setBlockGridVisible(settings.value(QStringLiteral("view/blockGrid"), true).toBool());
  for (QAction* a : m_viewMenu->actions()) {
    if (a->objectName() == QLatin1String("pixelGrid"))
      a->setChecked(m_canvas->pixelGridVisible());
    if (a->objectName() == QLatin1String("blockGrid"))
      a->setChecked(m_canvas->blockGridVisible());
  }
  updateRecentMenu();
}

void MainWindow::writeSettings() {
  if (!m_options.restoreSettings)
    return;
  QSettings settings;
  settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
  settings.setValue(QStringLiteral("window/state"), saveState());
  settings.setValue(QStringLiteral("files/lastDirectory"), m_lastDirectory);
  settings.setValue(QStringLiteral("files/recent"), m_recentFiles);
  settings.setValue(QStringLiteral("plan/live"), m_session->liveWanted());
  settings.setValue(QStringLiteral("tools/brushSize"), m_toolSettings->brushSize);
  settings.setValue(QStringLiteral("view/pixelGrid"), m_canvas->pixelGridVisible());
  settings.setValue(QStringLiteral("view/blockGrid"), m_canvas->blockGridVisible());
  settings.setValue(QStringLiteral("plan/planner"),
                    QString::fromStdString(m_document->plannerName()));
  QVariantMap parameters;
  for (const auto& [name, value] : m_document->parameters().values())
    parameters.insert(QString::fromStdString(name), QString::fromStdString(value));
  settings.setValue(QStringLiteral("plan/parameters"), parameters);
}

}  // namespace bd
