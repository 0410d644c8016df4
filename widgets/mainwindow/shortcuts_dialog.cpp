// SPDX-License-Identifier: MIT
#include "widgets/mainwindow/shortcuts_dialog.h"

#include <QAction>
#include <QDialogButtonBox>
#include <QEvent>
#include <QHeaderView>
#include <QRegularExpression>
#include <QTableWidget>
#include <QVBoxLayout>

namespace bd {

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
  m_table = new QTableWidget(static_cast<int>(m_actions.size()), 2, this);
  m_table->setObjectName(QStringLiteral("shortcutsTable"));
  m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_table->verticalHeader()->hide();
  m_table->horizontalHeader()->setStretchLastSection(true);
  layout->addWidget(m_table);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
  resize(460, 560);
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
      keys << key.toString(QKeySequence::NativeText);
    QString text = action->text();
    text.remove(QRegularExpression(QStringLiteral("&(?!&)")));
    m_table->setItem(row, 0, new QTableWidgetItem(text));
    m_table->setItem(row, 1, new QTableWidgetItem(keys.join(QStringLiteral(", "))));
  }
  m_table->resizeColumnToContents(0);
}

}  // namespace bd
