// SPDX-License-Identifier: MIT
#include "widgets/mainwindow/default_paths.h"

#include <QAction>
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QMenu>
#include <utility>

namespace bd {

namespace {

// True when `dir` is `root` or lies below it.
[[maybe_unused]] bool isInside(const QString& dir, const QString& root) {
  const QString d = QDir(dir).canonicalPath(), r = QDir(root).canonicalPath();
  return !r.isEmpty() && (d == r || d.startsWith(r + QLatin1Char('/')));
}

}  // namespace

QStringList dataDirectories() {
  QStringList roots;
  const QByteArray env = qgetenv("BULLDOZER_DATA_DIR");
  if (!env.isEmpty())
    roots << QString::fromLocal8Bit(env);
  const QString app = QCoreApplication::applicationDirPath();
  roots << QDir::cleanPath(app + QStringLiteral("/../share/bulldozer-studio")) << app;
#ifdef BULLDOZER_DATA_DIR
  roots << QStringLiteral(BULLDOZER_DATA_DIR);
#endif
#if defined(BULLDOZER_SOURCE_DIR) && defined(BULLDOZER_BINARY_DIR)
  if (isInside(app, QStringLiteral(BULLDOZER_BINARY_DIR)))
    roots << QStringLiteral(BULLDOZER_SOURCE_DIR);
#endif
  return roots;
}

QString findDataFile(const QString& relative) {
  for (const QString& root : dataDirectories()) {
    const QFileInfo info(QDir(root).filePath(relative));
    if (info.isFile())
      return info.absoluteFilePath();
  }
  return {};
}

QString findDataDirectory(const QString& relative) {
  for (const QString& root : dataDirectories()) {
    const QFileInfo info(QDir(root).filePath(relative));
    if (info.isDir())
      return info.absoluteFilePath();
  }
  return {};
}

QStringList exampleMaps() {
  const QString dir = findDataDirectory(QStringLiteral("maps"));
  if (dir.isEmpty())
    return {};
  QStringList files;
  const QDir maps(dir);
  for (const QString& name : maps.entryList({QStringLiteral("*.yaml")}, QDir::Files, QDir::Name))
    files << maps.absoluteFilePath(name);
  return files;
}

void addExampleMenu(QMenu* menu, std::function<void(const QString&)> open) {
  menu->setObjectName(QStringLiteral("exampleMenu"));
  const QStringList examples = exampleMaps();
  for (const QString& path : examples) {
    QAction* action = menu->addAction(QFileInfo(path).completeBaseName());
    action->setToolTip(QDir::toNativeSeparators(path));
    QObject::connect(action, &QAction::triggered, menu, [open, path] { open(path); });
  }
  menu->setEnabled(!examples.isEmpty());
}

}  // namespace bd
