// SPDX-License-Identifier: MIT
#include "widgets/fieldview/trace_step_text.h"

#include <QCoreApplication>
#include <QLocale>

#include "widgets/common/text_numbers.h"

namespace bd {

namespace {

// Counts and ids whole, values with one decimal, in the language's digits (text_numbers.h).
QString whole(int n) {
  return textNumber(n);
}

QString value(double v) {
  return textValue(v);
}

}  // namespace

QString describeStep(const FillEvent* event, int k, int count, int block) {
  if (!event) {
    if (count == 0)
      return QCoreApplication::translate("TraceCursor", "No local minimum: nothing to fill");
    return QCoreApplication::translate("TraceCursor", "Step 0 of %1: before the fill")
        .arg(whole(count));
  }
  if (block != 0 && block != event->block)
    return QCoreApplication::translate("TraceCursor",
                                       "Step %1 of %2: block %3 (its part node %4) raised %5 -> %6")
        .arg(whole(k))
        .arg(whole(count))
        .arg(whole(block))
        .arg(whole(event->block))
        .arg(value(event->before))
        .arg(value(event->after));
  return QCoreApplication::translate("TraceCursor", "Step %1 of %2: block %3 raised %4 -> %5")
      .arg(whole(k))
      .arg(whole(count))
      .arg(whole(event->block))
      .arg(value(event->before))
      .arg(value(event->after));
}

QString describeCycle(const FillCycle& cycle, int block) {
  return QCoreApplication::translate(
             "TraceCursor",
             "The literal ramp cycles at iteration %1: block %2, raised at iteration %3 to %4, is "
             "a local minimum again (all its neighbours are higher), so the rule would raise it "
             "lower and lower for ever. The fill stops here; the default ramp does not cycle.")
      .arg(whole(cycle.iteration))
      .arg(whole(block))
      .arg(whole(cycle.raisedAt))
      .arg(value(cycle.value));
}

}  // namespace bd
