// SPDX-License-Identifier: MIT
#include "widgets/compare/compare_views.h"

#include <QEvent>
#include <QHeaderView>
#include <QScrollBar>
#include <QSplitter>
#include <QStackedLayout>
#include <QTabWidget>
#include <QTableView>
#include <QTimer>
#include <algorithm>

namespace bd {

CompareViews::CompareViews(QTableView* table, QWidget* chart, QWidget* parent)
    : QWidget(parent), m_table(table), m_chart(chart) {
  m_splitter = new QSplitter(Qt::Horizontal, this);
  m_splitter->setObjectName(QStringLiteral("compareSplitter"));
  m_splitter->setChildrenCollapsible(false);
  m_tabs = new QTabWidget(this);
  m_tabs->setObjectName(QStringLiteral("compareTabs"));
  m_tabs->addTab(m_table, QString());
  m_tabs->addTab(m_chart, QString());
  m_stack = new QStackedLayout(this);
  m_stack->setContentsMargins(0, 0, 0, 0);
  m_stack->addWidget(m_tabs);
  m_stack->addWidget(m_splitter);
  m_texts.bind([this] {
    m_tabs->setTabText(m_tabs->indexOf(m_table), tr("Table"));
    m_tabs->setTabText(m_tabs->indexOf(m_chart), tr("Chart"));
  });
  // New rows widen the columns (they size to their contents): the arrangement may change.
  connect(m_table->horizontalHeader(), &QHeaderView::sectionResized, this,
          &CompareViews::arrangeLater);
}

int CompareViews::tableWidthNeeded() const {
  return m_table->horizontalHeader()->length() + m_table->verticalScrollBar()->sizeHint().width() +
         2 * m_table->frameWidth() + 2;
}

void CompareViews::arrangeLater() {
  if (m_arrangeQueued)
    return;
  m_arrangeQueued = true;
  QTimer::singleShot(0, this, [this] {
    m_arrangeQueued = false;
    arrange();
  });
}

void CompareViews::arrange() {
  const int table = tableWidthNeeded();
  const int chart = std::max(m_chart->minimumWidth(), m_chart->minimumSizeHint().width());
  const bool fits = width() >= table + m_splitter->handleWidth() + chart;
  if (fits != m_sideBySide) {
    m_sideBySide = fits;
    if (fits) {
      m_splitter->addWidget(m_table);  // taken out of the tabs
      m_splitter->addWidget(m_chart);
      m_table->show();  // the tabs had hidden the page not shown; a splitter shows both
      m_chart->show();
      m_stack->setCurrentWidget(m_splitter);
    } else {
      m_tabs->addTab(m_table, QString());
      m_tabs->addTab(m_chart, QString());
      m_tabs->setCurrentWidget(m_table);
      m_stack->setCurrentWidget(m_tabs);
      m_texts.retranslate();
    }
  }
  // Side by side the table keeps its columns whole and the chart takes the rest.
  if (m_sideBySide && m_table->width() < table)
    m_splitter->setSizes({table, std::max(chart, width() - table - m_splitter->handleWidth())});
}

void CompareViews::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  arrange();
}

void CompareViews::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    m_texts.retranslate();
    arrangeLater();  // other headers, other widths
  }
  QWidget::changeEvent(event);
}

}  // namespace bd
