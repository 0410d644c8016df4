// SPDX-License-Identifier: MIT
#include "widgets/mainwindow/default_paths.h"

#include <QAction>
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMenu>
#include <QStandardPaths>
#include <utility>

namespace bd {

namespace {

// The source tree an executable inside its build tree was built from: source_dir in the
// bulldozer-build-tree.txt (cmake/BuildTreePaths.cmake) of the executable's folder or a folder
// above it that names that folder as its binary_dir; "" for an installed copy, which has none.
QString buildTreeSourceDir(const QString& appDir) {
  for (QDir dir(appDir);;) {
    QFile file(dir.filePath(QStringLiteral("bulldozer-build-tree.txt")));
    if (file.open(QIODevice::ReadOnly | QIODevice::Text)) {
      QString source, binary;
      while (!file.atEnd()) {
        const QString line = QString::fromUtf8(file.readLine()).trimmed();
        if (line.startsWith(QLatin1String("source_dir=")))
          source = line.mid(11);
        else if (line.startsWith(QLatin1String("binary_dir=")))
          binary = line.mid(11);
      }
      if (!source.isEmpty() && QDir(binary).canonicalPath() == dir.canonicalPath())
        return source;
    }
    if (!dir.cdUp())
      return {};
  }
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
  const QString source = buildTreeSourceDir(app);
  if (!source.isEmpty())
    roots << source;
  return roots;
}

bool isShippedMap(const QString& path) {
  const QString file = QFileInfo(path).canonicalFilePath();
  if (file.isEmpty())
    return false;
  for (const QString& root : dataDirectories()) {
    const QString maps = QFileInfo(QDir(root).filePath(QStringLiteral("maps"))).canonicalFilePath();
    if (!maps.isEmpty() && (file == maps || file.startsWith(maps + QLatin1Char('/'))))
      return true;
  }
  return false;
}

QString documentsFolder() {
  const QString documents = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
  return !documents.isEmpty() && QFileInfo(documents).isDir() ? documents : QDir::homePath();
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
