// SPDX-License-Identifier: MIT
// Help > Keyboard Shortcuts: every action of the window that has a key, read from the actions
// themselves (the tools first), so the list cannot drift from what the keys do.
#pragma once

#include <QDialog>
#include <QList>

class QAction;
class QTableWidget;

namespace bd {

// The actions below `window` that have a shortcut, in creation order (the tools first), each once.
QList<QAction*> shortcutList(const QWidget& window);

class ShortcutsDialog : public QDialog {
  Q_OBJECT

 public:
  explicit ShortcutsDialog(QList<QAction*> actions, QWidget* parent = nullptr);

  QTableWidget* table() const { return m_table; }

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslateUi();

  QList<QAction*> m_actions;
  QTableWidget* m_table;
};

}  // namespace bd
