// SPDX-License-Identifier: MIT
// The shared base of the commands that swap the whole grid (NewMap, ResizeMap, ClearMap): it keeps
// the grid, start and goal before and after.
#pragma once


#include "widgets/document/document_command.h"
#include "widgets/document/map_document.h"

namespace bd {

class ReplaceMap : public DocumentCommand {
 public:
  void undo() override { m_document->applyMap(m_oldMap, m_oldStart, m_oldGoal); }
  void redo() override { m_document->applyMap(m_newMap, m_newStart, m_newGoal); }

 protected:
  ReplaceMap(MapDocument* document, OccupancyGrid newMap, Point2 newStart, Point2 newGoal)
      : m_document(document),
        m_oldMap(document->map()),
        m_newMap(std::move(newMap)),
        m_oldStart(document->start()),
        m_oldGoal(document->goal()),
        m_newStart(newStart),
        m_newGoal(newGoal) {}

 private:
  MapDocument* m_document;
  OccupancyGrid m_oldMap, m_newMap;
  Point2 m_oldStart, m_oldGoal, m_newStart, m_newGoal;
};

}  // namespace bd
