// SPDX-License-Identifier: MIT
// Changing one planner parameter, or the planner itself (with its parameter set).
// Consecutive changes of the same parameter (spin box steps) merge into one undo step.
#pragma once

#include <string>

#include "widgets/document/document_command.h"
#include "widgets/document/map_document.h"

namespace bd {

class ChangeParameter : public DocumentCommand {
 public:
  // One parameter; an empty value restores the spec's default (removes the entry).
  ChangeParameter(MapDocument* document, const std::string& name, const std::string& value);
  // The planner and its whole parameter set.
  ChangeParameter(MapDocument* document, std::string plannerName, ParameterSet parameters);

  void undo() override;
  void redo() override;
  int id() const override;
  bool mergeWith(const QUndoCommand* other) override;

 private:
  MapDocument* m_document;
  std::string m_name;  // empty for a planner change
  std::string m_oldPlanner, m_newPlanner;
  ParameterSet m_old, m_new;
};

}  // namespace bd
