// SPDX-License-Identifier: MIT
#include "widgets/compare/compare_csv.h"

#include <QCoreApplication>
#include <QSaveFile>
#include <QStringList>
#include <cmath>

namespace bd {

namespace {

// The translators' context of this file's texts (lupdate reads the macro's argument; a tr() of a
// free function would file them under the namespace).
struct Text {
  Q_DECLARE_TR_FUNCTIONS(CompareCsv)
};

QString number(double v) {
  if (std::isinf(v))
    return v > 0 ? QStringLiteral("inf") : QStringLiteral("-inf");
  return QString::number(v, 'g', 17);
}

// RFC 4180: a field with a comma, quote or line break is quoted, its quotes doubled.
QString field(const QString& text) {
  if (!text.contains(QLatin1Char(',')) && !text.contains(QLatin1Char('"')) &&
      !text.contains(QLatin1Char('\n')) && !text.contains(QLatin1Char('\r')))
    return text;
  QString quoted = text;
  quoted.replace(QLatin1String("\""), QLatin1String("\"\""));
  return QLatin1Char('"') + quoted + QLatin1Char('"');
}

QString line(const CompareRow& row) {
  const Result& r = row.result();
  const PathMetrics& m = row.metrics;
  QStringList cells{QString::fromStdString(row.entry.id), QString::fromLatin1(toString(r.status))};
  if (row.ok())
    cells << number(m.lengthPx) << number(m.lengthM) << number(row.timeMs())
          << number(m.minClearancePx) << number(m.minClearanceM) << QString::number(m.turns)
          << number(m.turningPerMetre);
  else
    cells << QString() << QString() << number(row.timeMs()) << QString() << QString() << QString()
          << QString();
  cells << field(QString::fromStdString(r.message));
  cells << number(row.minMs()) << number(row.maxMs()) << QString::number(row.runs());
  return cells.join(QLatin1Char(','));
}

}  // namespace

QString compareCsv(const std::vector<CompareRow>& rows) {
  QString csv = QStringLiteral(
      "planner,status,length_px,length_m,time_ms,min_clearance_px,min_clearance_m,turns,"
      "smoothness_rad_per_m,message,time_min_ms,time_max_ms,runs\n");
  for (const CompareRow& row : rows)
    csv += line(row) + QLatin1Char('\n');
  return csv;
}

QString saveCompareCsv(const std::vector<CompareRow>& rows, const QString& file) {
  QSaveFile out(file);
  if (!out.open(QIODevice::WriteOnly | QIODevice::Text))
    return Text::tr("cannot write %1: %2").arg(file, out.errorString());
  const QByteArray bytes = compareCsv(rows).toUtf8();
  if (out.write(bytes) != bytes.size()) {
    const QString problem = out.errorString();
    out.cancelWriting();
    return Text::tr("cannot write %1: %2").arg(file, problem);
  }
  if (!out.commit())
    return Text::tr("cannot write %1: %2").arg(file, out.errorString());
  return {};
}

}  // namespace bd
