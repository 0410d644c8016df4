// SPDX-License-Identifier: MIT
#include "widgets/compare/compare_dock.h"

#include <QEvent>

#include "widgets/compare/compare_panel.h"

namespace bd {

CompareDock::CompareDock(MapDocument* document, MapCanvas* canvas, Prompter* prompter,
                         PlanWorker::Factory factory, QWidget* parent)
    : QDockWidget(parent),
      m_panel(new ComparePanel(document, canvas, prompter, std::move(factory), this)) {
  m_texts.bind([this] { setWindowTitle(tr("Compare")); });
  setObjectName(QStringLiteral("compareDock"));
  setWidget(m_panel);
}

void CompareDock::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange)
    m_texts.retranslate();
  QDockWidget::changeEvent(event);
}

}  // namespace bd
