// SPDX-License-Identifier: MIT
// The comparison as a table: one row per planner run, the columns below (the CSV has the length
// in metres too). DisplayRole is the text shown (two decimals, three for time and clearance, the
// locale's separators), Qt::UserRole the exact value (a double, or an invalid QVariant where a
// failed plan has no figure), ToolTipRole the full status sentence. Stale rows (issue #26: planned
// on a map, start, goal or robot that has changed since) are greyed and italic, every cell's
// tooltip saying to run again.
#pragma once

#include <QAbstractTableModel>
#include <vector>

#include "widgets/compare/compare_row.h"

namespace bd {

class CompareTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  // TimeMs: the median of the timed runs; TimeRangeMs: their spread (UserRole: max - min; shown
  // as "min–max"), empty for one run.
  enum Column {
    Planner,
    Status,
    LengthPx,
    TimeMs,
    TimeRangeMs,
    ClearanceM,
    Turns,
    Smoothness,
    ColumnCount
  };

  explicit CompareTableModel(QObject* parent = nullptr);

  void setRows(std::vector<CompareRow> rows);
  void appendRow(CompareRow row);
  const std::vector<CompareRow>& rows() const { return m_rows; }
  // Every row stale or not, those appended after too, until setRows.
  void setStale(bool stale);
  bool isStale() const { return m_stale; }
  // The note a stale row's tooltip gives ("Out of date: ...; run again"), translated.
  static QString staleNote();

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

  // The exact figure of `column` for `row` (what UserRole gives): nothing for a failed plan's
  // path columns, and for Planner / Status.
  static QVariant value(const CompareRow& row, int column);

 private:
  static QString headerText(int section);  // a column's name and unit on one line
  std::vector<CompareRow> m_rows;
  bool m_stale = false;
};

}  // namespace bd
