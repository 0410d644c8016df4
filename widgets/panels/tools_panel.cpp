// SPDX-License-Identifier: MIT
#include "widgets/panels/tools_panel.h"

#include <QAction>
#include <QEvent>
#include <QFormLayout>
#include <QGridLayout>
#include <QLabel>
#include <QSpinBox>
#include <QToolButton>
#include <QVBoxLayout>

namespace bd {

ToolsPanel::ToolsPanel(const QList<QAction*>& toolActions, QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* grid = new QGridLayout;
  int i = 0;
  for (QAction* action : toolActions) {
    auto* button = new QToolButton(this);
    button->setDefaultAction(action);
    button->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    button->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    grid->addWidget(button, i / 2, i % 2);
    ++i;
  }
  layout->addLayout(grid);
  auto* form = new QFormLayout;
  m_brushSize = new QSpinBox(this);
  m_brushSize->setRange(1, 64);
  auto* label = new QLabel(this);
  form->addRow(label, m_brushSize);
  layout->addLayout(form);
  auto* hint = new QLabel(this);
  m_texts.bind([this, label, hint] {
    m_brushSize->setSuffix(tr(" px"));
    m_brushSize->setToolTip(tr("Width of the brush, eraser and line tools ([ and ] change it)"));
    label->setText(tr("Brush size"));
    hint->setText(
        tr("Left button: obstacle. Right button: free.\n"
           "Drag S and G with any tool.\nSpace+drag or middle button: pan."));
  });
  hint->setWordWrap(true);
  hint->setStyleSheet(QStringLiteral("color: palette(mid);"));
  layout->addWidget(hint);
  layout->addStretch(1);
  connect(m_brushSize, &QSpinBox::valueChanged, this, &ToolsPanel::brushSizeChanged);
}

int ToolsPanel::brushSize() const {
  return m_brushSize->value();
}
void ToolsPanel::setBrushSize(int size) {
  m_brushSize->setValue(size);
}

void ToolsPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    m_texts.retranslate();
  }
  QWidget::changeEvent(event);
}

}  // namespace bd
