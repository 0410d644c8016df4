// SPDX-License-Identifier: MIT
// TrackingPanel: the exports: a figure as PNG or PDF, the per-step log as CSV, each written
// atomically; the buttons' file dialogs.
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QSaveFile>

#include "planner/tracking/tracking_report.h"
#include "widgets/tracking/tracking_panel_ui.h"

namespace bd {

bool TrackingPanel::exportFigure(Figure figure, const QString& fileName, QString* error) const {
  const auto fail = [&](const QString& why) {
    if (error)
      *error = why;
    return false;
  };
  if (!m_run)
    return fail(tr("Nothing to export: run the tracking first."));
  const QString suffix = QFileInfo(fileName).suffix().toLower();
  if (suffix != "png" && suffix != "pdf")
    return fail(tr("%1: choose a .png or .pdf file name").arg(fileName));
  // Written next to the target and renamed over it: a failed export leaves the old file.
  const QString temporary = fileName + ".part." + suffix;
  QCustomPlot* plot = m_ui->figure(figure);
  const int width = 1200, height = figure == Figure::Commands ? 700 : 1000;
  const bool ok = suffix == "png" ? plot->savePng(temporary, width, height)
                                  : plot->savePdf(temporary, width, height);
  if (!ok) {
    QFile::remove(temporary);
    return fail(tr("%1: cannot be written").arg(fileName));
  }
  QFile::remove(fileName);
  if (!QFile::rename(temporary, fileName)) {
    QFile::remove(temporary);
    return fail(tr("%1: cannot be written").arg(fileName));
  }
  return true;
}

bool TrackingPanel::exportLog(const QString& fileName, QString* error) const {
  if (!m_run) {
    if (error)
      *error = tr("Nothing to export: run the tracking first.");
    return false;
  }
  QSaveFile file(fileName);
  const QByteArray text = QByteArray::fromStdString(trackingLogCsv(m_run->result));
  if (!file.open(QIODevice::WriteOnly) || file.write(text) != text.size() || !file.commit()) {
    if (error)
      *error = tr("%1: cannot be written (%2)").arg(fileName, file.errorString());
    return false;
  }
  return true;
}

void TrackingPanel::onExportPlotsClicked() {
  const Figure figure = static_cast<Figure>(m_ui->tabs->currentIndex());
  const QString fileName = QFileDialog::getSaveFileName(this, tr("Export plot"), "tracking.png",
                                                        tr("PNG image (*.png);;PDF (*.pdf)"));
  if (fileName.isEmpty())
    return;
  QString error;
  if (!exportFigure(figure, fileName, &error))
    QMessageBox::warning(this, tr("Export plot"), error);
}

void TrackingPanel::onExportLogClicked() {
  const QString fileName =
      QFileDialog::getSaveFileName(this, tr("Export log"), "tracking_log.csv", tr("CSV (*.csv)"));
  if (fileName.isEmpty())
    return;
  QString error;
  if (!exportLog(fileName, &error))
    QMessageBox::warning(this, tr("Export log"), error);
}

}  // namespace bd
