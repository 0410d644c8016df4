// SPDX-License-Identifier: MIT
#include "widgets/compare/compare_table_model.h"

#include <QColor>
#include <QFont>
#include <QLocale>
#include <cmath>

#include "widgets/canvas/overlay_painter.h"
#include "widgets/planning/plan_summary.h"

namespace bd {

CompareTableModel::CompareTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void CompareTableModel::setRows(std::vector<CompareRow> rows) {
  beginResetModel();
  m_rows = std::move(rows);
  m_stale = false;
  endResetModel();
}

void CompareTableModel::appendRow(CompareRow row) {
  const int at = static_cast<int>(m_rows.size());
  beginInsertRows({}, at, at);
  m_rows.push_back(std::move(row));
  endInsertRows();
}

void CompareTableModel::setStale(bool stale) {
  if (stale == m_stale)
    return;
  m_stale = stale;
  if (!m_rows.empty())
    emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
}

QString CompareTableModel::staleNote() {
  return tr("Out of date: the map, start, goal or robot changed since; run again");
}

int CompareTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(m_rows.size());
}

int CompareTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QVariant CompareTableModel::value(const CompareRow& row, int column) {
  if (column == TimeMs)
    return row.timeMs();  // failed plans took time too
  if (column == TimeRangeMs)
    return row.runs() > 1 ? QVariant(row.maxMs() - row.minMs()) : QVariant();
  if (!row.ok())
    return {};
  const PathMetrics& m = row.metrics;
  switch (column) {
    case LengthPx:
      return m.lengthPx;
    case ClearanceM:
      return m.minClearanceM;
    case Turns:
      return m.turns;
    case Smoothness:
      return m.turningPerMetre;
    default:
      return {};
  }
}

QVariant CompareTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount())
    return {};
  const CompareRow& row = m_rows[static_cast<std::size_t>(index.row())];
  const int column = index.column();
  if (role == Qt::UserRole)
    return value(row, column);
  if (role == Qt::DecorationRole && column == Planner)
    return m_stale ? staleOverlayColour(row.colour) : row.colour;  // as its path is drawn
  if (m_stale && role == Qt::ForegroundRole)
    return QColor(128, 128, 128);
  if (m_stale && role == Qt::FontRole) {
    QFont font;
    font.setItalic(true);
    return font;
  }
  if (m_stale && role == Qt::ToolTipRole && column != Status)
    return staleNote();
  if (role == Qt::ToolTipRole && column == Status) {
    const QString status =
        row.ok() ? compareStatusText(PlanStatus::Success) : failureText(row.response);
    return m_stale ? staleNote() + QLatin1Char('\n') + status : status;
  }
  if (role == Qt::TextAlignmentRole && column >= LengthPx)
    return QVariant(Qt::AlignRight | Qt::AlignVCenter);
  if (role != Qt::DisplayRole)
    return {};
  if (column == Planner)
    return compareEntryLabel(row.entry);
  if (column == Status)
    return compareStatusText(row.result().status);
  const QVariant v = value(row, column);
  if (!v.isValid())
    return QString();
  if (column == Turns)
    return QLocale().toString(v.toInt());
  if (column == TimeRangeMs)
    return QStringLiteral("%1–%2").arg(QLocale().toString(row.minMs(), 'f', 3),
                                       QLocale().toString(row.maxMs(), 'f', 3));
  if (std::isinf(v.toDouble()))
    return QStringLiteral("∞");
  return QLocale().toString(v.toDouble(), 'f', column == TimeMs || column == ClearanceM ? 3 : 2);
}

namespace {

// "Smoothness (rad/m)" as "Smoothness" over "(rad/m)": a column as wide as the longer line.
QString unitBelow(QString header) {
  const qsizetype unit = header.lastIndexOf(QLatin1String(" ("));
  if (unit > 0)
    header[unit] = QLatin1Char('\n');
  return header;
}

}  // namespace

QVariant CompareTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation == Qt::Horizontal && role == Qt::ToolTipRole) {
    if (section == LengthPx)
      return tr("Path length in map pixels, as the paper's tables give it");
    if (section == TimeMs)
      return tr(
          "Planning time as the planner reported it (Result::totalMs): the median of the "
          "timed runs, each planner run once before them to warm up");
    if (section == TimeRangeMs)
      return tr("The fastest and the slowest of the timed runs");
    if (section == ClearanceM)
      return tr("The least distance from the path to an obstacle, on the map as drawn");
    if (section == Turns)
      return tr("Waypoints where the heading changes");
    if (section == Smoothness)
      return tr("Heading change per metre travelled, in radians: lower is smoother");
  }
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
    return QAbstractTableModel::headerData(section, orientation, role);
  return unitBelow(headerText(section));
}

QString CompareTableModel::headerText(int section) {
  switch (section) {
    case Planner:
      return tr("Planner");
    case Status:
      return tr("Status");
    case LengthPx:
      return tr("Length (px)");
    case TimeMs:
      return tr("Time (ms)");
    case TimeRangeMs:
      return tr("Range (ms)");
    case ClearanceM:
      return tr("Clearance (m)");
    case Turns:
      return tr("Turns");
    case Smoothness:
      return tr("Smoothness (rad/m)");
    default:
      return {};
  }
}

}  // namespace bd
