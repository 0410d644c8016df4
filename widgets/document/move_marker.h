// SPDX-License-Identifier: MIT
// Moving the start or the goal marker. The moves of one drag merge into one undo step; a start move
// never merges with a goal move (they have different command ids).
#pragma once


#include "widgets/document/document_command.h"
#include "widgets/document/map_document.h"

namespace bd {

class MoveMarker : public DocumentCommand {
 public:
  enum class Marker { Start, Goal };
  MoveMarker(MapDocument* document, Marker marker, Point2 from, Point2 to, int dragId);

  void undo() override;
  void redo() override;
  int id() const override;
  bool mergeWith(const QUndoCommand* other) override;

 private:
  void apply(Point2 p);

  MapDocument* m_document;
  Marker m_marker;
  Point2 m_from;
  Point2 m_to;
  int m_dragId;
};

}  // namespace bd
