// SPDX-License-Identifier: MIT
#include "widgets/fieldview/trace_step_text.h"

#include <QCoreApplication>

namespace bd {

QString describeStep(const FillEvent* event, int k, int count, int block) {
  if (!event) {
    if (count == 0)
      return QCoreApplication::translate("TraceCursor", "No local minimum: nothing to fill");
    return QCoreApplication::translate("TraceCursor", "Step 0 of %1: before the fill").arg(count);
  }
  if (block != 0 && block != event->block)
    return QCoreApplication::translate("TraceCursor",
                                       "Step %1 of %2: block %3 (its part node %4) raised %5 -> %6")
        .arg(k)
        .arg(count)
        .arg(block)
        .arg(event->block)
        .arg(event->before, 0, 'f', 1)
        .arg(event->after, 0, 'f', 1);
  return QCoreApplication::translate("TraceCursor", "Step %1 of %2: block %3 raised %4 -> %5")
      .arg(k)
      .arg(count)
      .arg(event->block)
      .arg(event->before, 0, 'f', 1)
      .arg(event->after, 0, 'f', 1);
}

QString describeCycle(const FillCycle& cycle, int block) {
  return QCoreApplication::translate(
             "TraceCursor",
             "The literal ramp cycles at iteration %1: block %2, raised at iteration %3 to %4, is "
             "a local minimum again (all its neighbours are higher), so the rule would raise it "
             "lower and lower for ever. The fill stops here; the default ramp does not cycle.")
      .arg(cycle.iteration)
      .arg(block)
      .arg(cycle.raisedAt)
      .arg(cycle.value, 0, 'f', 1);
}

}  // namespace bd
