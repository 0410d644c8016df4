// SPDX-License-Identifier: MIT
#include "widgets/document/paint_cells.h"

#include <QCoreApplication>

#include "widgets/document/command_ids.h"

namespace bd {

namespace {

QString toolName(PaintTool tool) {
  switch (tool) {
    case PaintTool::Brush: return QCoreApplication::translate("Undo Commands", "Brush");
    case PaintTool::Eraser: return QCoreApplication::translate("Undo Commands", "Eraser");
    case PaintTool::Line: return QCoreApplication::translate("Undo Commands", "Line");
    case PaintTool::Rectangle: return QCoreApplication::translate("Undo Commands", "Rectangle");
    case PaintTool::Ellipse: return QCoreApplication::translate("Undo Commands", "Ellipse");
    case PaintTool::Polygon: return QCoreApplication::translate("Undo Commands", "Polygon");
    case PaintTool::BucketFill: return QCoreApplication::translate("Undo Commands", "Bucket Fill");
  }
  return {};
}

}  // namespace

PaintCells::PaintCells(MapDocument* document, std::vector<CellChange> changes, int strokeId,
                       PaintTool tool)
    : m_document(document), m_changes(std::move(changes)), m_strokeId(strokeId) {
  for (std::size_t i = 0; i < m_changes.size(); ++i)
    m_index.emplace(m_changes[i].cell, i);
  // The tool's own button paints its primary state (the Eraser's frees); the other the opposite.
  const CellState primary = tool == PaintTool::Eraser ? CellState::Free : CellState::Occupied;
  const bool other = !m_changes.empty() && m_changes.front().after != primary;
  setTextFn([tool, other] {
    if (!other)
      return toolName(tool);
    return tool == PaintTool::Eraser
               ? QCoreApplication::translate("Undo Commands", "Eraser (draw)")
               : QCoreApplication::translate("Undo Commands", "%1 (erase)").arg(toolName(tool));
  });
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
