// SPDX-License-Identifier: MIT
#include "widgets/mainwindow/app_icons.h"

#include <QAction>
#include <QFile>
#include <QWidget>

namespace bd {

QIcon applicationIcon() {
  QIcon icon;
  for (int size : {16, 24, 32, 48, 64, 128, 256})
    icon.addFile(QStringLiteral(":/icons/hicolor/%1x%1/apps/bulldozer-studio.png").arg(size),
                 QSize(size, size));
  return icon;
}

QIcon toolIcon(const QString& name) {
  const QString path = QStringLiteral(":/icons/tools/%1.svg").arg(name);
  return QFile::exists(path) ? QIcon(path) : QIcon();
}

namespace {

// The icon file's name for an action's object name ("tool_brush" -> "brush"), or an empty string
// for an action that has no icon.
QString iconName(const QString& objectName) {
  if (objectName.startsWith(QLatin1String("tool_")))
    return objectName.mid(5);
  static const QStringList toolbar{"undo", "redo",      "plan",     "cancel",
                                   "live", "pixelGrid", "blockGrid"};
  return toolbar.contains(objectName) ? objectName.toLower() : QString();
}

}  // namespace

int applyActionIcons(QWidget* root) {
  int given = 0;
  for (QAction* action : root->findChildren<QAction*>()) {
    const QString name = iconName(action->objectName());
    if (name.isEmpty() || !action->icon().isNull())
      continue;
    const QIcon icon = toolIcon(name);
    if (icon.isNull())
      continue;
    action->setIcon(icon);
    ++given;
  }
  return given;
}

}  // namespace bd
