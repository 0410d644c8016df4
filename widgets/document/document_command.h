// SPDX-License-Identifier: MIT
// The base of the document's undo commands: the command's text is kept as what it says (a
// function of the edit's arguments that calls translate("Undo Commands", ...)), not as the words
// of the language it was made in, so the History and the Undo action follow a language change
// (retranslateCommands).
#pragma once

#include <QString>
#include <QUndoCommand>
#include <functional>

class QUndoStack;

namespace bd {

class DocumentCommand : public QUndoCommand {
 public:
  using TextFn = std::function<QString()>;

  // Keeps `text` and shows it now.
  void setTextFn(TextFn text);
  // Shows the text in the language of the moment.
  void retranslate();

 private:
  TextFn m_text;
};

// Every command on `stack` in the language of the moment. The stack's views do not notice a text
// changing: the window refreshes them (the History view, the Undo action) after this.
void retranslateCommands(const QUndoStack& stack);

}  // namespace bd
