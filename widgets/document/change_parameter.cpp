// SPDX-License-Identifier: MIT
#include "widgets/document/change_parameter.h"

#include <QCoreApplication>

#include "widgets/common/parameter_names.h"
#include "widgets/document/command_ids.h"

namespace bd {

ChangeParameter::ChangeParameter(MapDocument* document, const std::string& name,
                                 const std::string& value)
    : m_document(document),
      m_name(name),
      m_oldPlanner(document->plannerName()),
      m_newPlanner(document->plannerName()),
      m_old(document->parameters()) {
  std::map<std::string, std::string> values = m_old.values();
  if (value.empty())
    values.erase(name);
  else
    values[name] = value;
  m_new = ParameterSet(values);
  setTextFn([name] {
    return QCoreApplication::translate("Undo Commands", "Change %1").arg(parameterDisplayName(name));
  });
}

ChangeParameter::ChangeParameter(MapDocument* document, std::string plannerName,
                                 ParameterSet parameters)
    : m_document(document),
      m_oldPlanner(document->plannerName()),
      m_newPlanner(std::move(plannerName)),
      m_old(document->parameters()),
      m_new(std::move(parameters)) {
  setTextFn([planner = m_newPlanner] {
    return QCoreApplication::translate("Undo Commands", "Change Planner to %1")
        .arg(plannerDisplayName(planner));
  });
}

void ChangeParameter::undo() {
  m_document->applyParameters(m_oldPlanner, m_old);
}
void ChangeParameter::redo() {
  m_document->applyParameters(m_newPlanner, m_new);
}
int ChangeParameter::id() const {
  return ChangeParameterId;
}

bool ChangeParameter::mergeWith(const QUndoCommand* other) {
  const auto* o = static_cast<const ChangeParameter*>(other);
  if (m_name.empty() || o->m_name != m_name)
    return false;
  m_new = o->m_new;
  return true;
}

}  // namespace bd
