// SPDX-License-Identifier: MIT
#include "widgets/fieldview/construction_step_text.h"

#include <QCoreApplication>
#include <QLocale>
#include <cmath>

#include "widgets/common/text_numbers.h"

namespace bd {

namespace {

// Numbers in the locale's digits and decimal sign (Arabic-Indic digits in Arabic, 40,6 in German),
// without group separators ("block 1234", "1000.0", as the views label them).
QString number(double v, int decimals = 1) {
  return textValue(v, decimals);
}

template <class Int>
QString count(Int n) {
  return textNumber(static_cast<qlonglong>(n));
}

// "(12.5, 3.0)"; where the decimal separator is a comma, "(12,5; 3,0)".
QString point(Point2 p) {
  const bool comma = QLocale().decimalPoint() == QStringLiteral(",");
  return (comma ? QStringLiteral("(%1; %2)") : QStringLiteral("(%1, %2)"))
      .arg(number(p.x), number(p.y));
}

int shown(const BlockLayout& layout, int node) {
  return layout.containsNode(node) ? layout.blockOf(node) : node;
}

QString describeDescent(const ConstructionRecord& record, int i, const BlockLayout& layout) {
  const DescentStep& d = record.descent[i];
  int passable = 0;
  for (const DescentNeighbour& n : d.neighbours)
    passable += n.enterable ? 1 : 0;
  const QString head = QCoreApplication::translate("ConstructionStep", "Descent %1 of %2: ")
                           .arg(count(i + 1))
                           .arg(count(record.descent.size()));
  if (d.to == 0)
    return head + QCoreApplication::translate(
                      "ConstructionStep",
                      "block %1 (%2) is stuck: none of its %3 passable neighbours is lower. The "
                      "fallback finishes the path with a grid Dijkstra.")
                      .arg(count(shown(layout, d.from)))
                      .arg(number(d.fromValue))
                      .arg(count(passable));
  double toValue = 0.0;
  for (const DescentNeighbour& n : d.neighbours)
    if (n.node == d.to)
      toValue = n.value;
  QString text = QCoreApplication::translate(
                     "ConstructionStep",
                     "block %1 (%2) -> block %3 (%4): the lowest of its %5 passable neighbours")
                     .arg(count(shown(layout, d.from)))
                     .arg(number(d.fromValue))
                     .arg(count(shown(layout, d.to)))
                     .arg(number(toValue))
                     .arg(count(passable));
  if (layout.goalBlock != 0 && d.to == layout.goalBlock)
    text += QCoreApplication::translate("ConstructionStep", ", the goal's block");
  return head + text;
}

QString describeSearch(const ConstructionRecord& record, int i, int round,
                       const BlockLayout& layout) {
  const BlockSearch& s = record.searches[i];
  const QString head = QCoreApplication::translate("ConstructionStep", "Block %1 (search %2 of %3)")
                           .arg(count(shown(layout, s.node)))
                           .arg(count(i + 1))
                           .arg(count(record.searches.size()));
  if (!s.found || s.history.rounds.empty())
    return head + QCoreApplication::translate("ConstructionStep",
                                              ": no allowed pixel in this block, no point chosen");
  const int last = static_cast<int>(s.history.rounds.size()) - 1;
  const OptimizerRound& r = s.history.rounds[std::min(round, last)];
  const QString name = QString::fromStdString(s.history.optimizer).toUpper();
  QString text =
      round == 0
          ? QCoreApplication::translate("ConstructionStep",
                                        ", %1 initialisation: %2 agents at random, best %3 at %4")
                .arg(name)
                .arg(count(r.agents.size()))
                .arg(number(r.bestValue), point(r.best))
          : QCoreApplication::translate("ConstructionStep",
                                        ", %1 round %2 of %3: best %4 at %5 after %6 evaluations")
                .arg(name)
                .arg(count(round))
                .arg(count(last))
                .arg(number(r.bestValue), point(r.best))
                .arg(count(r.evaluations));
  text += QStringLiteral("; ") + describeLeaders(s.history.optimizer);
  if (round >= last)
    text +=
        QCoreApplication::translate("ConstructionStep", ". The block's point: %1 (potential %2)")
            .arg(point(s.chosen), number(s.value));
  return head + text;
}

QString describeDetour(const ConstructionRecord& record, int i, int window) {
  const DetourRecord& d = record.detours[i];
  const QString head = QCoreApplication::translate("ConstructionStep", "Detour %1 of %2, %3 -> %4")
                           .arg(count(i + 1))
                           .arg(count(record.detours.size()))
                           .arg(point(d.from), point(d.to));
  if (d.windows.empty())
    return head + (d.keptStraight
                       ? QCoreApplication::translate("ConstructionStep", ": kept straight")
                       : QString());
  const DetourWindow& w = d.windows[std::min<std::size_t>(window, d.windows.size() - 1)];
  QString text = QCoreApplication::translate("ConstructionStep",
                                             ", window %1 of %2 (%3 x %4 px), %5 pixels expanded: ")
                     .arg(count(window + 1))
                     .arg(count(d.windows.size()))
                     .arg(count(w.window.x1 - w.window.x0))
                     .arg(count(w.window.y1 - w.window.y0))
                     .arg(count(w.expandedCount));
  const bool lastWindow = window + 1 >= static_cast<int>(d.windows.size());
  if (w.outcome != GridDijkstra::Outcome::Found)
    text += QCoreApplication::translate("ConstructionStep", "no way inside the window; it grows");
  else if (!lastWindow)
    text += QCoreApplication::translate(
                "ConstructionStep",
                "found one of cost %1 px, but a way leaving the window could cost as little as "
                "%2 px; it grows")
                .arg(number(w.cost), number(w.boundOutside));
  else if (d.keptStraight)
    text += QCoreApplication::translate(
        "ConstructionStep", "the straight segment is free and no detour costs less: kept straight");
  else if (std::isfinite(w.boundOutside))
    text += QCoreApplication::translate(
                "ConstructionStep",
                "the detour (%1 px) is shorter than any way leaving the window (at least %2 px)")
                .arg(number(w.cost), number(w.boundOutside));
  else
    text += QCoreApplication::translate("ConstructionStep",
                                        "the detour (%1 px), searched over the whole map")
                .arg(number(w.cost));
  return head + text;
}

QString describeTaut(const ConstructionRecord& record) {
  const TautRecord& t = record.taut;
  return QCoreApplication::translate(
             "ConstructionStep",
             "Taut path (not in the paper): pulled tight round the corners in its corridor, "
             "%1 px before, %2 px after, %3 px shorter (%4 waypoints moved)")
      .arg(number(t.lengthBefore), number(t.lengthAfter), number(t.lengthBefore - t.lengthAfter, 2))
      .arg(count(t.moves));
}

QString describeShortcut(const ConstructionRecord& record, int i) {
  const ShortcutDrop& s = record.shortcuts[i];
  return QCoreApplication::translate(
             "ConstructionStep",
             "Shortcut %1 of %2 (pass %3): %4 dropped, %5 and %6 see each other")
      .arg(count(i + 1))
      .arg(count(record.shortcuts.size()))
      .arg(count(s.pass))
      .arg(point(s.dropped), point(s.from), point(s.to));
}

}  // namespace

QString describeLeaders(const std::string& optimizer) {
  if (optimizer == "gwo")
    return QCoreApplication::translate(
        "ConstructionStep", "the pack follows its three best wolves, alpha, beta and delta");
  if (optimizer == "pso")
    return QCoreApplication::translate(
        "ConstructionStep", "each particle is pulled to its own best and to the swarm's best");
  if (optimizer == "ga")
    return QCoreApplication::translate("ConstructionStep",
                                       "the fittest individuals breed and the elite survives");
  if (optimizer == "abc")
    return QCoreApplication::translate("ConstructionStep",
                                       "the bees search around the best food sources");
  if (optimizer == "exact")
    return QCoreApplication::translate("ConstructionStep",
                                       "every pixel centre of the block is valued");
  return QString::fromStdString(optimizer);
}

QString describeConstructionStep(const ConstructionRecord& record, const ConstructionStep& step,
                                 const BlockLayout& layout) {
  switch (step.stage) {
    case ConstructionStage::Descent:
      return describeDescent(record, step.item, layout);
    case ConstructionStage::Search:
      return describeSearch(record, step.item, step.sub, layout);
    case ConstructionStage::Detour:
      return describeDetour(record, step.item, step.sub);
    case ConstructionStage::Shortcut:
      return describeShortcut(record, step.item);
    case ConstructionStage::Taut:
      return describeTaut(record);
  }
  return {};
}

}  // namespace bd
