// SPDX-License-Identifier: MIT
#include "widgets/document/paint_cells.h"

#include <QCoreApplication>

#include "widgets/document/command_ids.h"

namespace bd {

PaintCells::PaintCells(MapDocument* document, std::vector<CellChange> changes, int strokeId)
    : m_document(document), m_changes(std::move(changes)), m_strokeId(strokeId) {
  for (std::size_t i = 0; i < m_changes.size(); ++i)
    m_index.emplace(m_changes[i].cell, i);
  const bool erase = !m_changes.empty() && m_changes.front().after == CellState::Free;
  setText(erase ? QCoreApplication::translate("Undo Commands", "Erase Cells")
                : QCoreApplication::translate("Undo Commands", "Paint Cells"));
}

void PaintCells::undo() {
  m_document->applyCells(m_changes, false);
}
void PaintCells::redo() {
  m_document->applyCells(m_changes, true);
}
int PaintCells::id() const {
  return PaintCellsId;
}

bool PaintCells::mergeWith(const QUndoCommand* other) {
  const auto* o = static_cast<const PaintCells*>(other);
  if (o->m_strokeId != m_strokeId)
    return false;
  // A long stroke merges hundreds of samples: look cells up in the index, not the whole list.
  for (const auto& c : o->m_changes) {
    const auto [it, added] = m_index.emplace(c.cell, m_changes.size());
    if (added)
      m_changes.push_back(c);
    else
      m_changes[it->second].after = c.after;  // keep the oldest `before`
  }
  return true;
}

}  // namespace bd
