// SPDX-License-Identifier: MIT
#include "widgets/fieldview/fill_explorer.h"

#include <QEvent>
#include <QKeyEvent>
#include <QPainter>
#include <QShortcut>
#include <QStackedWidget>
#include <QTabWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <limits>

#include "widgets/export/figure_export.h"
#include "widgets/fieldview/block_search_view.h"
#include "widgets/fieldview/block_view.h"
#include "widgets/fieldview/field_view_2d.h"
#include "widgets/fieldview/field_view_3d.h"
#include "widgets/fieldview/fill_stepper.h"
#include "widgets/fieldview/path_construction_view.h"

namespace bd {

namespace {

// The finished path (all shortcuts applied), for the construction tab before any stepping.
PathConstructionState pathAtEnd(const ConstructionRecord& record) {
  PathConstructionState s;
  s.chosen = chosenPoints(record, static_cast<int>(record.searches.size()));
  s.path = pathAfterShortcuts(record, static_cast<int>(record.shortcuts.size()));
  return s;
}

// A block and a margin of a third of its side around it, within the map.
BlockGrid::Rect aroundBlock(const BlockGrid::Rect& r, int width, int height) {
  const int m = std::max(1, std::max(r.x1 - r.x0, r.y1 - r.y0) / 3);
  return {std::max(0, r.x0 - m), std::max(0, r.y0 - m), std::min(width, r.x1 + m),
          std::min(height, r.y1 + m)};
}

// The scene's potential over a rectangle, at its pixel centres (obstacles NaN: drawn dark).
Grid2D<double> sampleBlock(const FillScene& scene, const BlockGrid::Rect& r) {
  Grid2D<double> out(std::max(1, r.x1 - r.x0), std::max(1, r.y1 - r.y0),
                     std::numeric_limits<double>::quiet_NaN());
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) {
      const bool inside = x >= 0 && y >= 0 && x < scene.field.width() && y < scene.field.height();
      const bool blocked = !scene.obstacles.empty() && inside && scene.obstacles(x, y);
      if (inside && !blocked)
        out(x - r.x0, y - r.y0) = scene.field.at(x, y);
    }
  return out;
}

}  // namespace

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
  m_construction = new QStackedWidget(m_tabs);
  m_search = new BlockSearchView(m_construction);
  m_path = new PathConstructionView(m_construction);
  m_construction->addWidget(m_search);
  m_construction->addWidget(m_path);
  m_tabs->addTab(m_construction, QString());
  m_texts.bind([this] {
    m_tabs->setTabText(0, tr("Blocks"));
    m_tabs->setTabText(1, tr("Field 2-D"));
    m_tabs->setTabText(2, tr("Field 3-D"));
    m_tabs->setTabText(kConstructionTab, tr("Path construction"));
    m_tabs->setTabToolTip(kConstructionTab,
                          tr("After the fill: the search for a point inside each block (the "
                             "pack and its convergence), the Dijkstra detours and the shortcuts"));
  });
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(m_stepper);
  layout->addWidget(m_tabs, 1);
  connect(m_stepper, &FillStepper::stepChanged, this, &FillExplorer::showStep);
  connect(m_stepper, &FillStepper::stepChanged, this, &FillExplorer::followStep);
  installStepperKeys();
}

// The stepper's keys work wherever the focus is in the panel (a plot, the tab bar, the slider),
// not only on the stepper (#26). A text field keeps its own (it overrides these shortcuts), and
// the 3-D surface, a window of its own, hands its keys on to keyPressEvent (FieldView3D).
void FillExplorer::installStepperKeys() {
  const QKeyCombination keys[] = {Qt::Key_Left,
                                  Qt::Key_Right,
                                  Qt::Key_Home,
                                  Qt::Key_End,
                                  Qt::Key_PageUp,
                                  Qt::Key_PageDown,
                                  Qt::CTRL | Qt::Key_Left,
                                  Qt::CTRL | Qt::Key_Right};
  for (const QKeyCombination key : keys) {
    auto* shortcut = new QShortcut(QKeySequence(key), this);
    shortcut->setContext(Qt::WidgetWithChildrenShortcut);
    shortcut->setAutoRepeat(true);
    connect(shortcut, &QShortcut::activated, this,
            [this, key] { m_stepper->handleKey(key.key(), key.keyboardModifiers()); });
  }
}

void FillExplorer::keyPressEvent(QKeyEvent* event) {
  if (m_stepper->handleKey(event->key(), event->modifiers())) {
    event->accept();
    return;
  }
  QWidget::keyPressEvent(event);
}

// The views say what the stepper says: step 0 is the pixel potential and no path (there is none
// before the fill); a later step the block values at it; the path once it is finished, at the
// last step.
void FillExplorer::followStep(int k) {
  const FieldStage stage = k > 0 ? FieldStage::AfterFill : FieldStage::BeforeFill;
  m_field2D->setStage(stage);
  m_field3D->setStage(stage);
  const bool finished = k >= m_stepper->stepCount();
  m_blocks->setMarkers(m_scene.start, m_scene.goal, finished ? m_scene.path : Path{});
  m_field2D->setPathVisible(finished);
  m_field3D->setPathVisible(finished);
}

void FillExplorer::setScene(const FillScene& scene) {
  m_scene = scene;
  m_blocks->setBlockLayout(scene.blocks);
  m_blocks->setDescentStart(scene.startBlock());
  m_blocks->setUnreachable(scene.fill.unreachable);
  // The colour range only widens while stepping: shown the filled values first, the blocks keep
  // their colours from step 0 on, as they did when the dock opened at the last step.
  m_blocks->setValues(scene.fill.values.empty() ? scene.blockValues : scene.fill.values);
  m_field2D->setPathVisible(false);  // no path before the fill (followStep shows it at the end)
  m_field3D->setPathVisible(false);
  m_field2D->setScene(scene);
  m_field3D->setScene(scene);
  m_path->setMap(scene.obstacles, scene.start, scene.goal);
  m_path->setState(scene.construction ? pathAtEnd(*scene.construction) : PathConstructionState{});
  m_shownSearch = -1;
  m_longestSearch = 0;
  if (scene.construction)
    for (const BlockSearch& search : scene.construction->searches)
      m_longestSearch = std::max(m_longestSearch, static_cast<int>(search.history.rounds.size()));
  m_lastStage.reset();
  m_tabs->setTabEnabled(kConstructionTab, scene.construction.has_value());
  // emits stepChanged(0) -> showStep, followStep
  m_stepper->setTrace(scene.blockValues, scene.fill, scene.blocks, scene.construction);
}

QStringList FillExplorer::tabNames() {
  return {QStringLiteral("blocks"), QStringLiteral("field2d"), QStringLiteral("field3d"),
          QStringLiteral("construction")};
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
    case kConstructionTab:
      return exportWidgetFigure(*m_construction->currentWidget(), file,
                                QStringLiteral("Bulldozer Studio path construction"));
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

QImage FillExplorer::grabTabView() {
  if (m_tabs->currentIndex() == 2)
    return m_field3D->grabView();
  return m_tabs->currentWidget()->grab().toImage();
}

void FillExplorer::showStep(int k) {
  if (const auto c = m_stepper->constructionStep()) {
    showConstructionStep(*c);
    return;
  }
  m_lastStage.reset();
  m_blocks->setHighlightIsDescent(false);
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

void FillExplorer::showConstructionStep(const ConstructionStep& step) {
  const ConstructionRecord& record = *m_stepper->construction();
  const TraceCursor& cursor = m_stepper->cursor();
  m_blocks->setValues(cursor.values());
  m_field2D->setStepValues(cursor.values(), 0, {});
  m_field3D->setStepValues(cursor.values());
  if (step.stage == ConstructionStage::Descent) {
    const DescentStep& d = record.descent[step.item];
    std::vector<int> neighbours;
    for (const DescentNeighbour& n : d.neighbours)
      neighbours.push_back(n.node);
    m_blocks->setHighlight(d.to ? d.to : d.from, neighbours);
    m_blocks->setHighlightIsDescent(true);
  } else {
    m_blocks->setHighlight(0, {});
  }
  if (step.stage == ConstructionStage::Search) {
    if (m_shownSearch != step.item) {
      const BlockSearch& search = record.searches[step.item];
      const BlockGrid::Rect area = aroundBlock(search.rect, m_scene.field.width(),
                                               m_scene.field.height());
      m_search->setSearch(search, sampleBlock(m_scene, area), area, m_longestSearch);
      m_shownSearch = step.item;
    }
    m_search->setRound(step.sub);
    m_construction->setCurrentWidget(m_search);
  } else if (step.stage != ConstructionStage::Descent) {
    m_path->setState(constructionStateAt(record, step));
    m_construction->setCurrentWidget(m_path);
  }
  // A new stage brings its tab forward; within a stage the user's choice of tab stays.
  if (m_lastStage != step.stage)
    m_tabs->setCurrentIndex(step.stage == ConstructionStage::Descent ? 0 : kConstructionTab);
  m_lastStage = step.stage;
}

void FillExplorer::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    m_texts.retranslate();
  }
  QWidget::changeEvent(event);
}

}  // namespace bd
