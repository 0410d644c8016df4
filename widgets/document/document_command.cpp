// SPDX-License-Identifier: MIT
#include "widgets/document/document_command.h"

#include <QUndoStack>

namespace bd {

void DocumentCommand::setTextFn(TextFn text) {
  m_text = std::move(text);
  retranslate();
}

void DocumentCommand::retranslate() {
  if (m_text)
    setText(m_text());
}

void retranslateCommands(const QUndoStack& stack) {
  for (int i = 0; i < stack.count(); ++i) {
    // The stack hands its commands out read-only; their text is theirs to change, nothing else.
    auto* command = dynamic_cast<DocumentCommand*>(const_cast<QUndoCommand*>(stack.command(i)));
    if (command)
      command->retranslate();
  }
}

}  // namespace bd
