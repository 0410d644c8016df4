// SPDX-License-Identifier: MIT
// MainWindow: the status bar: the cursor read-out (the pixel, the world position, and what the
// current plan's field holds under the cursor), the zoom, the plan's status and its progress.
#include <QLabel>
#include <QProgressBar>
#include <QStatusBar>
#include <cmath>

#include "widgets/canvas/map_canvas.h"
#include "widgets/document/map_document.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/planning/plan_progress_bar.h"
#include "widgets/planning/plan_session.h"
#include "widgets/planning/plan_summary.h"

namespace bd {

void MainWindow::createStatusBar() {
  m_cursorLabel = new QLabel(this);
  m_blockLabel = new QLabel(this);
  m_zoomLabel = new QLabel(this);
  m_planLabel = new QLabel(this);
  m_planLabel->setObjectName(QStringLiteral("planStatus"));
  m_progress = new PlanProgressBar(m_cancelAction, this);
  m_progress->hide();
  auto* opening = new QProgressBar(this);  // busy while a file is read (openFileInBackground)
  opening->setRange(0, 0);
  opening->setMaximumWidth(120);
  opening->hide();
  m_openingIndicator = opening;
  statusBar()->addPermanentWidget(m_openingIndicator);
  statusBar()->addWidget(m_cursorLabel);
  statusBar()->addWidget(m_blockLabel);
  statusBar()->addPermanentWidget(m_planLabel);
  statusBar()->addPermanentWidget(m_progress);
  statusBar()->addPermanentWidget(m_zoomLabel);
  connect(m_canvas, &MapCanvas::cursorMoved, this, &MainWindow::onCursorMoved);
  connect(m_canvas, &MapCanvas::cursorLeft, this, [this] {
    m_cursorLabel->clear();
    m_blockLabel->clear();
  });
  connect(m_canvas, &MapCanvas::zoomChanged, this, &MainWindow::showZoom);
  m_texts.bind([this] { showZoom(m_canvas->zoom()); });
}

void MainWindow::onCursorMoved(Point2 p, bool inside) {
  if (!inside) {
    m_cursorLabel->setText(tr("outside the map"));
    m_blockLabel->clear();
    return;
  }
  const OccupancyGrid& map = m_document->map();
  const Point2 w = map.toWorld(p);
  const Cell c = cellOf(p);
  m_cursorLabel->setText(tr("px (%L1, %L2)  world (%L3, %L4) m")
                             .arg(c.col)
                             .arg(c.row)
                             .arg(w.x, 0, 'f', 2)
                             .arg(w.y, 0, 'f', 2));
  const auto& plan = m_session->current();
  const BulldozerArtifacts* field =
      plan && plan->result.artifacts && m_document->isSnapshot(plan->problem.map)
          ? plan->result.artifacts.get()
          : nullptr;
  if (!field || !field->field.inBounds(c)) {
    const int s = m_document->blockSize();
    const int cols = (map.width() + s - 1) / s;
    m_blockLabel->setText(tr("block %L1").arg((c.row / s) * cols + c.col / s + 1));
    return;
  }
  const int block = field->blocks.blockAt(p);
  const int node = field->blocks.nodeAt(p);  // its part, when a wall cuts the block
  QString text = node != block ? tr("block %L1 (part node %L2)").arg(block).arg(node)
                               : tr("block %L1").arg(block);
  if (block > 0) {
    const double before = field->blocks.value(node);
    const double after = node - 1 < static_cast<int>(field->fill.values.size())
                             ? field->fill.values[node - 1]
                             : before;
    text += after != before
                ? tr(" value %L1 (filled %L2)").arg(before, 0, 'f', 2).arg(after, 0, 'f', 2)
                : tr(" value %L1").arg(before, 0, 'f', 2);
  }
  text += tr("  potential %L1").arg(field->field.at(c), 0, 'f', 2);
  m_blockLabel->setText(text);
}

void MainWindow::showZoom(double zoom) {
  m_zoomLabel->setText(tr("Zoom %L1%").arg(std::lround(zoom * 100)));
}

// Issue #26: a short line that fits beside the cursor read-out; the whole status and the
// planner's own words (English, with its numbers) in its tooltip.
void MainWindow::showPlanStatus(const PlanResponse& response) {
  const QString planner = QString::fromStdString(response.plannerName);
  // Each part isolated (U+2068 ... U+2069) in a paragraph of the window's direction (a label
  // takes its direction from its first letter otherwise): in Arabic the Latin planner's name
  // stays first, on the right, instead of ending the status on the left.
  const QChar direction(layoutDirection() == Qt::RightToLeft ? 0x200F : 0x200E);
  m_planLabel->setText(QStringLiteral("%1\u2068%2\u2069: \u2068%3\u2069")
                           .arg(direction)
                           .arg(planner, shortStatusText(response)));
  // Short enough to keep whole: the cursor read-out and a status message give way to it.
  m_planLabel->setMinimumWidth(m_planLabel->sizeHint().width());
  QString details = QStringLiteral("%1: %2").arg(planner, statusText(response));
  const QString message = QString::fromStdString(response.result.message);
  if (!message.isEmpty() && !details.contains(message))
    details += QLatin1Char('\n') + message;
  m_planLabel->setToolTip(details);
}

}  // namespace bd
