// SPDX-License-Identifier: MIT
// Switching the language at run time (View > Language, setLanguage): every text the window shows
// follows, Arabic lays the window out right to left while the map and the plots keep x to the
// right, numbers follow the language, and the choice persists.
#include <gtest/gtest.h>
#include <qcustomplot.h>

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QFormLayout>
#include <QUndoView>
#include <QDockWidget>
#include <QFile>
#include <QGroupBox>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QSet>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableView>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <memory>

#include "tests/support/build_tree_qt.h"
#include "tests/widgets/test_window.h"
#include "widgets/canvas/map_canvas.h"
#include "widgets/compare/compare_entry.h"
#include "widgets/compare/compare_row.h"
#include "widgets/compare/compare_table_model.h"
#include "widgets/export/figure_export.h"
#include "widgets/document/map_document.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/mainwindow/translation.h"
#include "widgets/panels/parameters_panel.h"

namespace bd {
namespace {

// The English sources that translations/bulldozer-studio_<code>.ts translates into something else,
// read from the file itself (not through the code under test).
QSet<QString> translatedSources(const QString& code) {
  QFile file(test::qSourcePath("translations/bulldozer-studio_%1.ts").arg(code));
  EXPECT_TRUE(file.open(QIODevice::ReadOnly));
  QXmlStreamReader xml(&file);  // a plural message's translation holds its forms as children
  QSet<QString> sources;
  QString source;
  while (!xml.atEnd()) {
    if (xml.readNext() != QXmlStreamReader::StartElement)
      continue;
    if (xml.name() == QLatin1String("source"))
      source = xml.readElementText();
    else if (xml.name() == QLatin1String("translation") &&
             xml.readElementText(QXmlStreamReader::IncludeChildElements) != source)
      sources.insert(source);
  }
  return sources;
}

// Every text a person reads in the window: actions (menus, toolbar, tools), menus, labels,
// buttons, group boxes, tabs and dock titles, shown or not (closed docks included).
QStringList shownTexts(const QWidget& window) {
  QStringList texts;
  for (const QAction* a : window.findChildren<QAction*>())
    texts << a->text() << a->toolTip() << a->iconText();
  for (const QMenu* m : window.findChildren<QMenu*>())
    texts << m->title();
  for (const QLabel* l : window.findChildren<QLabel*>())
    texts << l->text() << l->toolTip();
  for (const QAbstractButton* b : window.findChildren<QAbstractButton*>())
    texts << b->text() << b->toolTip();
  for (const QGroupBox* g : window.findChildren<QGroupBox*>())
    texts << g->title();
  for (const QDockWidget* d : window.findChildren<QDockWidget*>())
    texts << d->windowTitle();
  for (const QTabWidget* t : window.findChildren<QTabWidget*>())
    for (int i = 0; i < t->count(); ++i)
      texts << t->tabText(i);
  for (const QCustomPlot* plot : window.findChildren<QCustomPlot*>())
    for (const QCPAxisRect* rect : plot->axisRects())
      for (const QCPAxis* axis : rect->axes())
        texts << axis->label();
  for (const QCustomPlot* plot : window.findChildren<QCustomPlot*>())
    for (int i = 0; i < plot->itemCount(); ++i)
      if (const auto* caption = qobject_cast<const QCPItemText*>(plot->item(i)))
        texts << caption->text();
  texts.removeAll(QString());
  return texts;
}

QStringList menuTitles(const MainWindow& window) {
  QStringList titles;
  for (QAction* a : window.menuBar()->actions())
    titles << a->text();
  return titles;
}

QAction* languageAction(const MainWindow& window, const QString& code) {
  return window.findChild<QAction*>(QStringLiteral("language_") + code);
}

class LanguageTest : public ::testing::Test {
 protected:
  void SetUp() override {
    setLanguage(QStringLiteral("en"));
    m_window = std::make_unique<MainWindow>(test::windowOptions(m_prompter, m_dir.path()));
    QApplication::processEvents();
  }
  void TearDown() override {
    setLanguage(QStringLiteral("en"));
    QApplication::processEvents();
    QSettings().remove(QStringLiteral("ui/language"));
  }
  // Switches through the Language menu, as a person does.
  void choose(const QString& code) {
    QAction* action = languageAction(*m_window, code);
    ASSERT_NE(action, nullptr) << code.toStdString();
    action->trigger();
    QApplication::processEvents();  // the LanguageChange events are posted
  }

  test::ScriptedPrompter m_prompter;
  QTemporaryDir m_dir;
  std::unique_ptr<MainWindow> m_window;
};

TEST_F(LanguageTest, ArabicThenBackToEnglishAtRunTime) {
  const QStringList english = menuTitles(*m_window);
  ASSERT_TRUE(english.contains(QStringLiteral("&File"))) << english.join(' ').toStdString();
  ASSERT_EQ(m_window->layoutDirection(), Qt::LeftToRight);

  choose(QStringLiteral("ar"));
  const QStringList arabic = menuTitles(*m_window);
  EXPECT_TRUE(arabic.contains(QStringLiteral("ملف"))) << arabic.join(' ').toStdString();
  ASSERT_EQ(arabic.size(), english.size());
  for (int i = 0; i < arabic.size(); ++i)
    EXPECT_NE(arabic[i], english[i]) << english[i].toStdString() << " was not translated";
  EXPECT_EQ(QGuiApplication::layoutDirection(), Qt::RightToLeft);
  EXPECT_EQ(m_window->layoutDirection(), Qt::RightToLeft);
  for (QDockWidget* dock : m_window->findChildren<QDockWidget*>())
    EXPECT_EQ(dock->layoutDirection(), Qt::RightToLeft) << dock->objectName().toStdString();
  // The map and the plots keep their geometry: x to the right.
  EXPECT_EQ(m_window->canvas()->layoutDirection(), Qt::LeftToRight);
  for (QCustomPlot* plot : m_window->findChildren<QCustomPlot*>())
    EXPECT_EQ(plot->layoutDirection(), Qt::LeftToRight);

  choose(QStringLiteral("en"));
  EXPECT_EQ(menuTitles(*m_window), english);
  EXPECT_EQ(m_window->layoutDirection(), Qt::LeftToRight);
  EXPECT_EQ(QGuiApplication::layoutDirection(), Qt::LeftToRight);
}

// Nothing the window shows is left in English when the language has a translation for it: every
// action, menu, label, button, group box, tab, dock title and plot axis, closed panels included.
TEST_F(LanguageTest, NothingLeftInEnglishThatHasATranslation) {
  for (const QString& code : {QStringLiteral("ar"), QStringLiteral("de")}) {
    const QSet<QString> translated = translatedSources(code);
    ASSERT_GT(translated.size(), 300) << code.toStdString();
    const QStringList before = shownTexts(*m_window);
    int englishBefore = 0;
    for (const QString& text : before)
      englishBefore += translated.contains(text) ? 1 : 0;
    ASSERT_GT(englishBefore, 100) << "the walk must see the window's English texts";

    choose(code);
    for (const QString& text : shownTexts(*m_window))
      EXPECT_FALSE(translated.contains(text))
          << code.toStdString() << ": still English: " << text.toStdString();
    choose(QStringLiteral("en"));
    QStringList after = shownTexts(*m_window);
    QStringList expected = before;
    after.sort();  // rebuilt panels (Parameters) list their new labels last
    expected.sort();
    EXPECT_EQ(after, expected) << "back in English, the same texts";
  }
}

TEST_F(LanguageTest, GermanMenusAndKeysInGerman) {
  choose(QStringLiteral("de"));
  EXPECT_TRUE(menuTitles(*m_window).contains(QStringLiteral("&Datei")));
  EXPECT_EQ(m_window->layoutDirection(), Qt::LeftToRight);
  // Qt's own translation is loaded too: "Ctrl" is "Strg" in German shortcut texts.
  const QString save = QKeySequence(QKeySequence::Save).toString(QKeySequence::NativeText);
  EXPECT_TRUE(save.startsWith(QStringLiteral("Strg"))) << save.toStdString();
}

TEST_F(LanguageTest, TheChoicePersistsAndSystemFollowsTheSystem) {
  choose(QStringLiteral("ar"));
  EXPECT_EQ(storedLanguage(), QStringLiteral("ar"));
  EXPECT_TRUE(languageAction(*m_window, QStringLiteral("ar"))->isChecked());
  choose(QStringLiteral("system"));
  EXPECT_EQ(storedLanguage(), QString());
  EXPECT_EQ(chosenLanguage(), QString());
  EXPECT_TRUE(languageAction(*m_window, QStringLiteral("system"))->isChecked());
  EXPECT_FALSE(languageAction(*m_window, QStringLiteral("ar"))->isChecked());
  EXPECT_EQ(resolveLanguage(QString()), resolveLanguage(QLocale::system().name()));
}

// Issue #26: an underlined mnemonic letter breaks Arabic letter joining: Arabic menus have none
// (German keeps its own, "&Datei").
TEST_F(LanguageTest, ArabicMenusHaveNoMnemonics) {
  choose(QStringLiteral("ar"));
  const QRegularExpression mnemonic(QStringLiteral("&(?!&)"));
  for (const QMenu* menu : m_window->menuBar()->findChildren<QMenu*>()) {
    EXPECT_FALSE(menu->title().contains(mnemonic)) << menu->title().toStdString();
    for (const QAction* action : menu->actions())
      EXPECT_FALSE(action->text().contains(mnemonic)) << action->text().toStdString();
  }
  choose(QStringLiteral("de"));
  EXPECT_TRUE(menuTitles(*m_window).contains(QStringLiteral("&Datei")));
}

// Issue #26: an edit's text is kept as the edit, not as the words of the language it was made
// in: after a switch to German the Undo action and the History speak German, not "Rückgängig
// Change block".
TEST_F(LanguageTest, AnEditsUndoTextAndHistoryEntryFollowTheLanguage) {
  m_window->document()->changeParameter("block", "7");
  auto* undo = m_window->findChild<QAction*>(QStringLiteral("undo"));
  ASSERT_NE(undo, nullptr);
  ASSERT_EQ(undo->text(), QStringLiteral("&Undo Change Block size"));
  auto* history = m_window->findChild<QUndoView*>();
  ASSERT_NE(history, nullptr);
  auto entry = [history] { return history->model()->index(1, 0).data().toString(); };
  ASSERT_EQ(entry(), QStringLiteral("Change Block size"));

  choose(QStringLiteral("de"));
  EXPECT_EQ(undo->text(), QStringLiteral("&Rückgängig Blockgröße ändern"));
  EXPECT_EQ(entry(), QStringLiteral("Blockgröße ändern"));
  choose(QStringLiteral("en"));
  EXPECT_EQ(undo->text(), QStringLiteral("&Undo Change Block size"));
  EXPECT_EQ(entry(), QStringLiteral("Change Block size"));
}

// The numbers of an edit's text are shown in the language's digits too, after the edit was made.
TEST_F(LanguageTest, AnEditsNumbersFollowTheLanguage) {
  m_window->document()->resizeMap(123, 45);
  auto* undo = m_window->findChild<QAction*>(QStringLiteral("undo"));
  ASSERT_TRUE(undo->text().contains(QStringLiteral("123 x 45"))) << undo->text().toStdString();
  choose(QStringLiteral("ar"));
  EXPECT_TRUE(undo->text().contains(QStringLiteral("\u0661\u0662\u0663"))) << undo->text().toStdString();
  EXPECT_FALSE(undo->text().contains(QRegularExpression(QStringLiteral("[0-9]"))));
}

// Issue #26: the Parameters panel names the parameters and their choices in the language; the
// document keeps the keys.
TEST_F(LanguageTest, GermanParametersShowTranslatedNamesAndKeepTheKeys) {
  m_window->document()->changePlanner("bulldozer", {});
  choose(QStringLiteral("de"));
  ParametersPanel* panel = m_window->parametersPanel();
  QWidget* block = panel->editor("block");
  ASSERT_NE(block, nullptr);
  auto* form = qobject_cast<QFormLayout*>(block->parentWidget()->layout());
  ASSERT_NE(form, nullptr);
  auto* label = qobject_cast<QLabel*>(form->labelForField(block));
  ASSERT_NE(label, nullptr);
  EXPECT_EQ(label->text(), QStringLiteral("Blockgröße"));
  auto* fill = qobject_cast<QComboBox*>(panel->editor("fill"));
  ASSERT_NE(fill, nullptr);
  EXPECT_EQ(fill->itemText(fill->findData(QStringLiteral("paper"))), QStringLiteral("Paper-Rampe"));
  fill->setCurrentIndex(fill->findData(QStringLiteral("flood")));
  EXPECT_EQ(m_window->document()->parameters().raw("fill").value_or(""), "flood");
}

// Issue #26: the compare dock's table headers, legend and result words are translated: the
// helpers outside a class ask under their own context ("CompareEntry", "CompareRow",
// "FigureExport"), the one lupdate files them under (no fallback to the namespace's).
TEST_F(LanguageTest, TheCompareHeadersLegendAndResultWordsAreTranslated) {
  auto* table = m_window->findChild<QTableView*>(QStringLiteral("compareTable"));
  ASSERT_NE(table, nullptr);
  auto header = [table](int column) {
    return table->model()->headerData(column, Qt::Horizontal).toString().toStdString();
  };
  CompareEntry adaptive;
  adaptive.id = "adaptive-apf";
  adaptive.plannerName = "adaptive-apf";
  ASSERT_EQ(header(CompareTableModel::Planner), "Planner");
  ASSERT_EQ(compareEntryLabel(adaptive).toStdString(), "Adaptive APF");
  choose(QStringLiteral("de"));
  EXPECT_EQ(header(CompareTableModel::Planner), "Planer");
  // The unit goes on the header's second line (the table's columns fit from 1024 px up).
  EXPECT_EQ(header(CompareTableModel::LengthPx), "Länge\n(px)");
  EXPECT_EQ(compareEntryLabel(adaptive).toStdString(), "Adaptives APF");
  EXPECT_EQ(compareEntryLabel(*findCompareEntry("bulldozer-exact")).toStdString(),
            "Bulldozer (exakt)");
  EXPECT_EQ(compareStatusText(PlanStatus::NoPath).toStdString(), "Kein Pfad");
  EXPECT_TRUE(figureFileFilter().startsWith(QStringLiteral("PNG-Bild")))
      << figureFileFilter().toStdString();
}

// Issue #26: "Change Planner to %1" names the planner as the window does ("A*", "Adaptive APF"),
// not by its key ("astar"), in the language of the moment.
TEST_F(LanguageTest, ThePlannersUndoTextNamesItAndFollowsTheLanguage) {
  auto* undo = m_window->findChild<QAction*>(QStringLiteral("undo"));
  ASSERT_NE(undo, nullptr);
  m_window->document()->changePlanner("astar", {});
  EXPECT_EQ(undo->text().toStdString(), "&Undo Change Planner to A*");
  m_window->document()->changePlanner("adaptive-apf", {});
  EXPECT_EQ(undo->text().toStdString(), "&Undo Change Planner to Adaptive APF");
  choose(QStringLiteral("de"));
  EXPECT_EQ(undo->text().toStdString(), "&Rückgängig Planer zu Adaptives APF wechseln");
  auto* selector = m_window->findChild<QComboBox*>(QStringLiteral("plannerSelector"));
  ASSERT_NE(selector, nullptr);
  EXPECT_EQ(selector->currentText().toStdString(), "Adaptives APF");
  EXPECT_EQ(selector->currentData().toString(), QStringLiteral("adaptive-apf"));  // the key kept
}

// Numbers shown to a person follow the language: Arabic-Indic digits in the zoom percentage.
TEST_F(LanguageTest, NumbersFollowTheLanguage) {
  auto zoomText = [this] {
    for (QLabel* label : m_window->statusBar()->findChildren<QLabel*>())
      if (label->text().contains(QLatin1Char('%')))
        return label->text();
    return QString();
  };
  const QString english = zoomText();
  ASSERT_FALSE(english.isEmpty());
  ASSERT_TRUE(english.contains(QRegularExpression(QStringLiteral("[0-9]"))));
  choose(QStringLiteral("ar"));
  const QString arabic = zoomText();
  EXPECT_TRUE(arabic.contains(QRegularExpression(QStringLiteral("[\\x{0660}-\\x{0669}]"))))
      << arabic.toStdString();
  EXPECT_FALSE(arabic.contains(QRegularExpression(QStringLiteral("[0-9]"))))
      << arabic.toStdString();
}

}  // namespace
}  // namespace bd
