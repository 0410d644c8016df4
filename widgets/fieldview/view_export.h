// SPDX-License-Identifier: MIT
// The field views' "Export View..." (their context menus, File > Export View): a file dialog
// offering PNG, SVG and PDF (widgets/export/figure_export.h), the problem in a dialog.
#pragma once

#include <QString>
#include <functional>

class QWidget;

namespace bd {

// Writes the view to `file` (format by extension); returns the problem, empty on success.
using ViewExporter = std::function<QString(const QString& file)>;

// Asks for a file and exports; a failure is shown in a dialog. `name` is the suggested file name.
void exportViewWithDialog(QWidget* parent, const QString& name, const ViewExporter& exporter);

// Gives `view` a context menu with "Export View..." (and keeps the menu's text translated).
void installExportMenu(QWidget* view, const QString& name, ViewExporter exporter);

}  // namespace bd
