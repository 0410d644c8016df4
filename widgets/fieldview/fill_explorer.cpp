// SPDX-License-Identifier: MIT
#include "widgets/fieldview/fill_explorer.h"

#include <QEvent>
#include <QPainter>
#include <QTabWidget>
#include <QVBoxLayout>

#include "widgets/fieldview/block_view.h"
#include "widgets/fieldview/field_view_2d.h"
#include "widgets/fieldview/field_view_3d.h"
#include "widgets/fieldview/fill_stepper.h"

namespace bd {

FillExplorer::FillExplorer(QWidget* parent) : QWidget(parent) {
  m_stepper = new FillStepper(this);
  m_tabs = new QTabWidget(this);
  m_blocks = new BlockView(m_tabs);
  m_field2D = new FieldView2D(m_tabs);
  m_field3D = new FieldView3D(m_tabs);
  m_blocks->setLayoutDirection(Qt::LeftToRight);  // a map: x to the right in every language
  m_tabs->addTab(m_blocks, QString());
  m_tabs->addTab(m_field2D, QString());
  m_tabs->addTab(m_field3D, QString());
  m_texts.bind([this] {
    m_tabs->setTabText(0, tr("Blocks"));
    m_tabs->setTabText(1, tr("Field 2-D"));
    m_tabs->setTabText(2, tr("Field 3-D"));
  });
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(m_stepper);
  layout->addWidget(m_tabs, 1);
  connect(m_stepper, &FillStepper::stepChanged, this, &FillExplorer::showStep);
  // Stepping through the fill is about the filled field: a step shown in "before" would show
  // nothing moving, so the field views switch to the block values once the user steps.
  connect(m_stepper, &FillStepper::stepChanged, this, [this] {
    if (m_stepper->step() < m_stepper->stepCount()) {
      m_field2D->setStage(FieldStage::AfterFill);
      m_field3D->setStage(FieldStage::AfterFill);
    }
  });
}

void FillExplorer::setScene(const FillScene& scene) {
  m_scene = scene;
  m_blocks->setBlockLayout(scene.blocks);
  m_blocks->setDescentStart(scene.startBlock());
  m_blocks->setMarkers(scene.start, scene.goal, scene.path);
  m_field2D->setScene(scene);
  m_field3D->setScene(scene);
  // emits stepChanged -> showStep
  m_stepper->setTrace(scene.blockValues, scene.fill, scene.blocks);
}

QStringList FillExplorer::tabNames() {
  return {QStringLiteral("blocks"), QStringLiteral("field2d"), QStringLiteral("field3d")};
}

bool FillExplorer::showTab(const QString& name) {
  const int i = tabNames().indexOf(name);
  if (i < 0)
    return false;
  m_tabs->setCurrentIndex(i);
  return true;
}

QString FillExplorer::currentViewName() const {
  return tabNames().value(m_tabs->currentIndex());
}

QString FillExplorer::exportCurrentView(const QString& file) {
  switch (m_tabs->currentIndex()) {
    case 0:
      return m_blocks->exportFigure(file);
    case 1:
      return m_field2D->exportFigure(file);
    default:
      return m_field3D->exportFigure(file);
  }
}

QImage FillExplorer::grabCurrentView() {
  if (m_tabs->currentIndex() == 2) {
    // The surface is a native window: painted into the grab of the panel where it sits.
    QImage image = grab().toImage();
    const QImage view = m_field3D->grabView();
    QPainter painter(&image);
    const QPoint at = m_field3D->mapTo(this, QPoint(0, 0));
    painter.drawImage(QRectF(at, QSizeF(m_field3D->size())), view);
    return image;
  }
  return grab().toImage();
}

void FillExplorer::showStep(int k) {
  const TraceCursor& cursor = m_stepper->cursor();
  const FillEvent* event = cursor.event(k);
  std::vector<int> neighbours;
  if (event) {
    for (const auto& [id, value] : event->neighbours)
      neighbours.push_back(id);
  }
  const int raised = event ? event->block : 0;
  m_blocks->setValues(cursor.values());
  m_blocks->setHighlight(raised, neighbours);
  m_field2D->setStepValues(cursor.values(), raised, neighbours);
  m_field3D->setStepValues(cursor.values());
}

void FillExplorer::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    m_texts.retranslate();
  }
  QWidget::changeEvent(event);
}

}  // namespace bd
