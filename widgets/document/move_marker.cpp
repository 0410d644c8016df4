// SPDX-License-Identifier: MIT
#include "widgets/document/move_marker.h"

#include <QCoreApplication>

#include "widgets/document/command_ids.h"

namespace bd {

MoveMarker::MoveMarker(MapDocument* document, Marker marker, Point2 from, Point2 to, int dragId)
    : m_document(document), m_marker(marker), m_from(from), m_to(to), m_dragId(dragId) {
  setTextFn([marker] {
    return marker == Marker::Start ? QCoreApplication::translate("Undo Commands", "Move Start")
                                   : QCoreApplication::translate("Undo Commands", "Move Goal");
  });
}

void MoveMarker::apply(Point2 p) {
  if (m_marker == Marker::Start)
    m_document->applyStart(p);
  else
    m_document->applyGoal(p);
}

void MoveMarker::undo() {
  apply(m_from);
}
void MoveMarker::redo() {
  apply(m_to);
}
int MoveMarker::id() const {
  return m_marker == Marker::Start ? MoveStartId : MoveGoalId;
}

bool MoveMarker::mergeWith(const QUndoCommand* other) {
  // Same id, so the same marker.
  const auto* o = static_cast<const MoveMarker*>(other);
  if (m_dragId == 0 || o->m_dragId != m_dragId)
    return false;
  m_to = o->m_to;
  return true;
}

}  // namespace bd
