// SPDX-License-Identifier: MIT
// Where the application finds its shipped data (the maps/ folder): $BULLDOZER_DATA_DIR, then the
// share directory beside the executable (../share/bulldozer-studio, wherever it is installed), then
// the install prefix it was configured for, and, for an executable inside its build tree only, the
// source tree it was built from, which the build tree's bulldozer-build-tree.txt names (the binary
// holds no build machine's path; an installed copy never reads the build machine's sources).
#pragma once

#include <QString>
#include <QStringList>
#include <functional>

class QMenu;

namespace bd {

// The data directories in the order they are searched (existing or not).
QStringList dataDirectories();

// The absolute path of `relative` (e.g. "maps/map4.yaml") in the first data directory holding it,
// or an empty string.
QString findDataFile(const QString& relative);

// The absolute path of the directory `relative` (e.g. "maps") in the first data directory holding
// it, or an empty string.
QString findDataDirectory(const QString& relative);

// The example maps and scenarios (*.yaml in the maps directory found), sorted by name.
QStringList exampleMaps();

// Whether `path` is one of the shipped maps or their folder (a data directory's maps folder): a
// place to read from, not to save into.
bool isShippedMap(const QString& path);

// Where file dialogs start when the user has no folder of their own yet: the documents folder
// (QStandardPaths::DocumentsLocation), else the home folder.
QString documentsFolder();

// Fills `menu` (File > Open Example) with exampleMaps(), one entry per file named by its base
// name; picking one calls `open` with its path. Disabled when there are none.
void addExampleMenu(QMenu* menu, std::function<void(const QString&)> open);

}  // namespace bd
