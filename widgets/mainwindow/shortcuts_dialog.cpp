// SPDX-License-Identifier: MIT
#include "widgets/mainwindow/shortcuts_dialog.h"

#include <QAction>
#include <QDialogButtonBox>
#include <QEvent>
#include <QHeaderView>
#include <QRegularExpression>
#include <QTableWidget>
#include <QVBoxLayout>

#include <iterator>

#include "widgets/mainwindow/action_keys.h"

namespace bd {

namespace {

struct Gesture {
  const char* what;  // context bd::ShortcutsDialog
  const char* keys;
};

// What the mouse does on the map and the keys that are no action of the window's: the Fill dock's
// stepper (widgets/fieldview/fill_stepper.cpp) and the Polygon tool.
const Gesture kGestures[] = {
    {QT_TRANSLATE_NOOP("bd::ShortcutsDialog", "Draw with the tool (Brush: obstacles; Eraser: free)"),
     QT_TRANSLATE_NOOP("bd::ShortcutsDialog", "Left drag")},
    {QT_TRANSLATE_NOOP("bd::ShortcutsDialog", "Draw the other state (Brush: free; Eraser: obstacles)"),
     QT_TRANSLATE_NOOP("bd::ShortcutsDialog", "Right drag")},
    {QT_TRANSLATE_NOOP("bd::ShortcutsDialog", "A square, a circle, a line in 45 degree steps"),
     QT_TRANSLATE_NOOP("bd::ShortcutsDialog", "Shift + drag")},
    {QT_TRANSLATE_NOOP("bd::ShortcutsDialog", "Move the start or the goal (any tool)"),
     QT_TRANSLATE_NOOP("bd::ShortcutsDialog", "Drag S or G")},
    {QT_TRANSLATE_NOOP("bd::ShortcutsDialog", "Pan the map"),
     QT_TRANSLATE_NOOP("bd::ShortcutsDialog", "Middle drag, or Space + left drag")},
    {QT_TRANSLATE_NOOP("bd::ShortcutsDialog", "Zoom at the cursor"),
     QT_TRANSLATE_NOOP("bd::ShortcutsDialog", "Ctrl + wheel")},
    {QT_TRANSLATE_NOOP("bd::ShortcutsDialog", "Scroll up and down, or sideways"),
     QT_TRANSLATE_NOOP("bd::ShortcutsDialog", "Wheel, Shift + wheel")},
    {QT_TRANSLATE_NOOP("bd::ShortcutsDialog", "Polygon: add a corner, close the polygon"),
     QT_TRANSLATE_NOOP("bd::ShortcutsDialog", "Click; double-click or Enter")},
    {QT_TRANSLATE_NOOP("bd::ShortcutsDialog", "Polygon: remove the last corner, drop the polygon"),
     QT_TRANSLATE_NOOP("bd::ShortcutsDialog", "Backspace; Esc")},
    {QT_TRANSLATE_NOOP("bd::ShortcutsDialog", "Fill stepper: first step, last step"),
     QT_TRANSLATE_NOOP("bd::ShortcutsDialog", "Home, End")},
    {QT_TRANSLATE_NOOP("bd::ShortcutsDialog", "Fill stepper: step back, step forward"),
     QT_TRANSLATE_NOOP("bd::ShortcutsDialog", "Left, Right")},
    {QT_TRANSLATE_NOOP("bd::ShortcutsDialog", "Fill stepper: previous phase, next phase"),
     QT_TRANSLATE_NOOP("bd::ShortcutsDialog", "Page Up, Page Down")},
    {QT_TRANSLATE_NOOP("bd::ShortcutsDialog", "Fill stepper: previous block, next block"),
     QT_TRANSLATE_NOOP("bd::ShortcutsDialog", "Ctrl + Left, Ctrl + Right")},
    {QT_TRANSLATE_NOOP("bd::ShortcutsDialog", "Fill stepper: play or pause"),
     QT_TRANSLATE_NOOP("bd::ShortcutsDialog", "Space")},
};

QTableWidgetItem* heading(const QString& text) {
  auto* item = new QTableWidgetItem(text);
  QFont font = item->font();
  font.setBold(true);
  item->setFont(font);
  return item;
}

}  // namespace

QList<QAction*> shortcutList(const QWidget& window) {
  QList<QAction*> list;
  for (QAction* action : window.findChildren<QAction*>())
    if (!action->shortcut().isEmpty() && !list.contains(action))
      list << action;
  return list;
}

ShortcutsDialog::ShortcutsDialog(QList<QAction*> actions, QWidget* parent)
    : QDialog(parent), m_actions(std::move(actions)) {
  setObjectName(QStringLiteral("shortcutsDialog"));
  auto* layout = new QVBoxLayout(this);
  m_table = new QTableWidget(static_cast<int>(m_actions.size() + 1 + std::size(kGestures)), 2, this);
  m_table->setObjectName(QStringLiteral("shortcutsTable"));
  m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_table->verticalHeader()->hide();
  m_table->horizontalHeader()->setStretchLastSection(true);
  layout->addWidget(m_table);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
  resize(560, 640);
  retranslateUi();
}

void ShortcutsDialog::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange)
    retranslateUi();
  QDialog::changeEvent(event);
}

void ShortcutsDialog::retranslateUi() {
  setWindowTitle(tr("Keyboard Shortcuts"));
  m_table->setHorizontalHeaderLabels({tr("Action"), tr("Keys")});
  for (int row = 0; row < m_actions.size(); ++row) {
    const QAction* action = m_actions[row];
    QStringList keys;
    for (const QKeySequence& key : action->shortcuts())
      keys << keyText(key);  // "Ctrl++" left to right in an Arabic table too
    m_table->setItem(row, 0, new QTableWidgetItem(stripMnemonic(action->text())));
    m_table->setItem(row, 1, new QTableWidgetItem(keys.join(QStringLiteral(", "))));
  }
  int row = static_cast<int>(m_actions.size());
  m_table->setItem(row, 0, heading(tr("The mouse on the map, the Polygon tool, the Fill stepper")));
  m_table->setItem(row, 1, heading(QString()));
  for (const Gesture& g : kGestures) {
    ++row;
    m_table->setItem(row, 0, new QTableWidgetItem(tr(g.what)));
    m_table->setItem(row, 1, new QTableWidgetItem(tr(g.keys)));
  }
  m_table->resizeColumnToContents(0);
}

}  // namespace bd
