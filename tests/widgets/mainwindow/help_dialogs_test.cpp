// SPDX-License-Identifier: MIT
// Help > About (version, licences, the paper) and Help > Keyboard Shortcuts (read from the
// window's actions).
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QRegularExpression>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <memory>

#include "bulldozer/version.h"
#include "tests/widgets/test_window.h"
#include "widgets/mainwindow/about_dialog.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/mainwindow/shortcuts_dialog.h"
#include "widgets/tools/abstract_tool.h"

namespace bd {
namespace {

TEST(AboutDialog, ShowsTheVersionFromCMake) {
  AboutDialog about;
  EXPECT_TRUE(about.heading().contains(QStringLiteral(BULLDOZER_PROJECT_VERSION)))
      << about.heading().toStdString();
  EXPECT_TRUE(about.heading().contains(QString::fromLatin1(kRevision)));
  EXPECT_EQ(QString::fromLatin1(kVersion), QStringLiteral(BULLDOZER_PROJECT_VERSION));
}

// Each linked library with the licence its Debian 12 package declares (debian/copyright).
TEST(AboutDialog, NamesEveryLinkedLibraryAndItsLicence) {
  AboutDialog about;
  const QString body = about.body();
  const std::pair<const char*, const char*> libraries[] = {
      {"Qt", "LGPL-3.0"},       {"Eigen", "MPL-2.0"},
      {"OpenCV", "Apache-2.0"}, {"QCustomPlot", "GPL-3.0-or-later"},
      {"OMPL", "BSD-3-Clause"}, {"yaml-cpp", "MIT"},
      {"nlohmann-json", "MIT"}, {"Qt Data Visualization", "GPL-3.0-only"}};
  for (const auto& [name, licence] : libraries) {
    // One table row: the name (a link) and, two cells on, the licence.
    const QRegularExpression row(
        QStringLiteral(">%1</a></td><td>[^<]*</td><td>[^<]*%2")
            .arg(QRegularExpression::escape(name), QRegularExpression::escape(licence)));
    EXPECT_TRUE(body.contains(row)) << name << " with " << licence;
  }
  EXPECT_TRUE(body.contains(QStringLiteral("MIT licence")));
}

TEST(AboutDialog, LinksThePaper) {
  AboutDialog about;
  const QString body = about.body();
  EXPECT_TRUE(
      body.contains(QStringLiteral("The Bulldozer Technique: Efficient Elimination of "
                                   "Local Minima Traps for APF-Based Robot Navigation")));
  EXPECT_TRUE(body.contains(QStringLiteral("Baziyad")));
  EXPECT_TRUE(body.contains(QStringLiteral("href=\"") + AboutDialog::paperUrl().toHtmlEscaped()))
      << body.toStdString();
}

// The list comes from the actions: every tool's key is there, with the tool's name, and a key
// given to an action later shows up without touching the dialog.
TEST(ShortcutsDialog, ListsEveryToolsKeyFromItsAction) {
  test::ScriptedPrompter prompter;
  QTemporaryDir dir;
  MainWindow window(test::windowOptions(prompter, dir.path()));
  auto rowOf = [](const QTableWidget& table, const QString& key) {
    for (int r = 0; r < table.rowCount(); ++r)
      if (table.item(r, 1)->text() == key)
        return r;
    return -1;
  };
  int tools = 0;
  for (const QString id :
       {"brush", "eraser", "line", "rectangle", "ellipse", "polygon", "bucket", "start", "goal"}) {
    AbstractTool* tool = window.toolById(id);
    if (!tool)
      continue;
    ++tools;
    ShortcutsDialog dialog(shortcutList(window));
    const QString key = tool->shortcut().toString(QKeySequence::NativeText);
    ASSERT_FALSE(key.isEmpty()) << id.toStdString();
    const int row = rowOf(*dialog.table(), key);
    ASSERT_GE(row, 0) << id.toStdString() << " " << key.toStdString();
    EXPECT_EQ(dialog.table()->item(row, 0)->text(), tool->name());
  }
  EXPECT_GE(tools, 8);

  auto* zoomIn = window.findChild<QAction*>(QStringLiteral("plan"));
  ASSERT_NE(zoomIn, nullptr);
  zoomIn->setShortcut(QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_P));
  ShortcutsDialog dialog(shortcutList(window));
  EXPECT_GE(rowOf(*dialog.table(),
                  QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_P).toString(QKeySequence::NativeText)),
            0);
}

// Issue #26: the keys that are no action's are listed too: the mouse on the map, the Polygon tool's
// and the Fill stepper's keys.
TEST(ShortcutsDialog, ListsTheMouseGesturesAndTheFillSteppersKeys) {
  test::ScriptedPrompter prompter;
  QTemporaryDir dir;
  MainWindow window(test::windowOptions(prompter, dir.path()));
  ShortcutsDialog dialog(shortcutList(window));
  QStringList keys;
  for (int r = 0; r < dialog.table()->rowCount(); ++r)
    if (const QTableWidgetItem* item = dialog.table()->item(r, 1))
      keys << item->text();
  for (const char* key : {"Ctrl + wheel", "Middle drag, or Space + left drag", "Right drag",
                          "Shift + drag", "Home, End", "Left, Right", "Space"})
    EXPECT_TRUE(keys.contains(QString::fromLatin1(key))) << key;
}

// Triggers `action` and runs `check` on the modal dialog it opens, then closes that dialog. Returns
// false when no dialog opened (trigger() then returns at once, without a modal dialog to see).
template <class Check>
bool inTheDialogItOpens(QAction* action, Check check) {
  bool opened = false;
  QTimer poll;
  poll.setInterval(5);
  QObject::connect(&poll, &QTimer::timeout, [&] {
    auto* dialog = qobject_cast<QDialog*>(QApplication::activeModalWidget());
    if (!dialog || !dialog->isVisible())
      return;
    poll.stop();
    opened = true;
    check(*dialog);
    dialog->reject();
  });
  poll.start();
  action->trigger();  // runs the dialog's exec() until the check above closes it
  return opened;
}

// Help > About and Help > Keyboard Shortcuts (F1) each open their dialog, modal over the window,
// with its content.
TEST(ShortcutsDialog, HelpMenuOpensBoth) {
  test::ScriptedPrompter prompter;
  QTemporaryDir dir;
  MainWindow window(test::windowOptions(prompter, dir.path()));
  window.show();
  QAction* about = window.findChild<QAction*>(QStringLiteral("about"));
  ASSERT_NE(about, nullptr);
  QAction* shortcuts = window.findChild<QAction*>(QStringLiteral("keyboardShortcuts"));
  ASSERT_NE(shortcuts, nullptr);
  EXPECT_EQ(shortcuts->shortcut(), QKeySequence(Qt::Key_F1));

  bool sawAbout = false;
  EXPECT_TRUE(inTheDialogItOpens(about, [&](QDialog& d) {
    auto* dialog = qobject_cast<AboutDialog*>(&d);
    ASSERT_NE(dialog, nullptr) << d.metaObject()->className();
    EXPECT_EQ(dialog->parentWidget(), &window);
    EXPECT_TRUE(dialog->heading().contains(QStringLiteral(BULLDOZER_PROJECT_VERSION)));
    EXPECT_TRUE(dialog->body().contains(QStringLiteral("Baziyad")));
    sawAbout = true;
  })) << "Help > About opened no dialog";
  EXPECT_TRUE(sawAbout);

  bool sawShortcuts = false;
  EXPECT_TRUE(inTheDialogItOpens(shortcuts, [&](QDialog& d) {
    auto* dialog = qobject_cast<ShortcutsDialog*>(&d);
    ASSERT_NE(dialog, nullptr) << d.metaObject()->className();
    EXPECT_EQ(dialog->parentWidget(), &window);
    const QTableWidget& table = *dialog->table();
    EXPECT_GT(table.rowCount(), shortcutList(window).size());  // and the mouse's gestures
    bool f1 = false;
    for (int r = 0; r < table.rowCount(); ++r)
      f1 |= table.item(r, 1)->text() == QKeySequence(Qt::Key_F1).toString(QKeySequence::NativeText) &&
            table.item(r, 0)->text() == shortcuts->text().remove(QLatin1Char('&'));
    EXPECT_TRUE(f1) << "no row for F1, Keyboard Shortcuts";
    sawShortcuts = true;
  })) << "Help > Keyboard Shortcuts opened no dialog";
  EXPECT_TRUE(sawShortcuts);
  EXPECT_EQ(QApplication::activeModalWidget(), nullptr);  // both closed again
}

}  // namespace
}  // namespace bd
