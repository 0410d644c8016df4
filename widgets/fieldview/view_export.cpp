// SPDX-License-Identifier: MIT
#include "widgets/fieldview/view_export.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileDialog>
#include <QMenu>
#include <QMessageBox>
#include <QWidget>

#include "widgets/export/figure_export.h"

namespace bd {

void exportViewWithDialog(QWidget* parent, const QString& name, const ViewExporter& exporter) {
  const QString file = QFileDialog::getSaveFileName(
      parent, QCoreApplication::translate("ViewExport", "Export View"),
      QDir::home().filePath(name + QStringLiteral(".png")), figureFileFilter());
  if (file.isEmpty())
    return;
  const QString problem = exporter(file);
  if (!problem.isEmpty())
    QMessageBox::warning(parent, QCoreApplication::translate("ViewExport", "Cannot Export View"),
                         problem);
}

void installExportMenu(QWidget* view, const QString& name, ViewExporter exporter) {
  view->setContextMenuPolicy(Qt::CustomContextMenu);
  QObject::connect(view, &QWidget::customContextMenuRequested, view,
                   [view, name, exporter = std::move(exporter)](const QPoint& at) {
                     QMenu menu(view);
                     QAction* action = menu.addAction(
                         QCoreApplication::translate("ViewExport", "Export View..."));
                     if (menu.exec(view->mapToGlobal(at)) == action)
                       exportViewWithDialog(view, name, exporter);
                   });
}

}  // namespace bd
