// SPDX-License-Identifier: MIT
#pragma once

#include <QWidget>

#include "widgets/common/retranslator.h"

class QSplitter;
class QStackedLayout;
class QTabWidget;
class QTableView;

namespace bd {

// The comparison's table and chart: side by side where the table's every column and the chart's
// minimum fit, else the chart in a tab behind the table (issue #26: at 1400 x 900 the Smoothness
// column was behind the table's horizontal scroll bar; at 1024 x 768 there is no room for both).
class CompareViews : public QWidget {
  Q_OBJECT

 public:
  CompareViews(QTableView* table, QWidget* chart, QWidget* parent = nullptr);

  bool sideBySide() const { return m_sideBySide; }
  // The table's width with every column whole (the columns size to their contents).
  int tableWidthNeeded() const;

 protected:
  void resizeEvent(QResizeEvent* event) override;
  void changeEvent(QEvent* event) override;

 private:
  void arrange();
  void arrangeLater();

  Retranslator m_texts;
  QTableView* m_table;
  QWidget* m_chart;
  QStackedLayout* m_stack;
  QSplitter* m_splitter;
  QTabWidget* m_tabs;
  bool m_sideBySide = false;
  bool m_arrangeQueued = false;
};

}  // namespace bd
