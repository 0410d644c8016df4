// SPDX-License-Identifier: MIT
// Painting cells free or occupied. All samples of one brush stroke merge into one undo step.
#pragma once

#include <map>
#include <vector>

#include "widgets/document/document_command.h"
#include "widgets/document/map_document.h"

namespace bd {

class PaintCells : public DocumentCommand {
 public:
  // Named after `tool` in the History ("Rectangle"; "Rectangle (erase)" for the other button).
  PaintCells(MapDocument* document, std::vector<CellChange> changes, int strokeId, PaintTool tool);

  void undo() override;
  void redo() override;
  int id() const override;
  bool mergeWith(const QUndoCommand* other) override;

 private:
  MapDocument* m_document;
  std::vector<CellChange> m_changes;  // each cell at most once, in the order first painted
  std::map<Cell, std::size_t> m_index;  // cell -> its entry in m_changes (merging stays cheap)
  int m_strokeId;
};

}  // namespace bd
