// SPDX-License-Identifier: MIT
// MainWindow: the actions, the menus and the toolbar, built by hand: each text bound to the
// Retranslator, so that it follows the language of the moment.
#include <QAction>
#include <QActionGroup>
#include <QDockWidget>
#include <QKeySequence>
#include <QMenuBar>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>

#include "widgets/canvas/map_canvas.h"
#include "widgets/document/map_document.h"
#include "widgets/mainwindow/about_dialog.h"
#include "widgets/mainwindow/action_keys.h"
#include "widgets/mainwindow/default_paths.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/mainwindow/menu_shortcut_style.h"
#include "widgets/mainwindow/shortcuts_dialog.h"
#include "widgets/mainwindow/translation.h"
#include "widgets/planning/plan_session.h"
#include "widgets/robot/robot_panel.h"
#include "widgets/tools/abstract_tool.h"

namespace bd {

QAction* MainWindow::makeAction(const TextFn& text, const QKeySequence& key, const QString& name) {
  auto* action = new QAction(this);
  action->setShortcut(key);
  action->setObjectName(name);
  m_texts.bind([action, text] {
    action->setText(text());
    action->setToolTip(withKeys(stripMnemonic(text()), action->shortcut()));
  });
  return action;
}

QAction* MainWindow::makeAction(const TextFn& text, QKeySequence::StandardKey key,
                                const QString& name) {
  QAction* action = makeAction(text, QKeySequence(), name);
  action->setShortcuts(key);  // every key the platform binds to it, not only the first
  action->setToolTip(withKeys(stripMnemonic(text()), action->shortcut()));
  return action;
}

QAction* MainWindow::addMenuAction(QMenu* menu, const TextFn& text, const QKeySequence& key) {
  QAction* action = menu->addAction(QString());
  action->setShortcut(key);
  m_texts.bind([action, text] { action->setText(text()); });
  return action;
}

QAction* MainWindow::addMenuAction(QMenu* menu, const TextFn& text,
                                   QKeySequence::StandardKey key) {
  QAction* action = addMenuAction(menu, text);
  action->setShortcuts(key);
  return action;
}

QMenu* MainWindow::addMenu(QMenu* parent, const TextFn& title) {
  QMenu* menu = parent ? parent->addMenu(QString()) : menuBar()->addMenu(QString());
  m_texts.bind([menu, title] { menu->setTitle(title()); });
  return menu;
}

void MainWindow::createActions() {
  m_planAction = makeAction([] { return tr("&Plan"); }, Qt::Key_F5, QStringLiteral("plan"));
  connect(m_planAction, &QAction::triggered, this, &MainWindow::plan);
  m_cancelAction =
      makeAction([] { return tr("&Cancel"); }, QKeySequence::Cancel, QStringLiteral("cancel"));
  m_cancelAction->setEnabled(false);
  connect(m_cancelAction, &QAction::triggered, this, &MainWindow::cancelPlan);
  m_liveAction = makeAction([] { return tr("&Live Mode"); }, QKeySequence(Qt::CTRL | Qt::Key_L),
                            QStringLiteral("live"));
  m_liveAction->setCheckable(true);
  m_liveAction->setChecked(m_session->liveMode());
  m_texts.bind([this] {
    m_planAction->setToolTip(
        withKeys(tr("Plan a path from the start to the goal"), m_planAction->shortcut()));
    m_cancelAction->setToolTip(
        withKeys(tr("Stop the plan being made"), m_cancelAction->shortcut()));
    m_liveAction->setToolTip(
        withKeys(tr("Re-plan while you drag the markers or draw"), m_liveAction->shortcut()));
  });
  connect(m_liveAction, &QAction::toggled, this, [this](bool on) {
    m_session->setLiveWanted(on);
    setLiveMode(on);
  });
  m_saveAction = makeAction([] { return tr("&Save"); }, QKeySequence::Save, QStringLiteral("save"));
  connect(m_saveAction, &QAction::triggered, this, &MainWindow::save);
}

void MainWindow::createMenus() {
  QMenu* file = addMenu(nullptr, [] { return tr("&File"); });
  connect(addMenuAction(
              file, [] { return tr("&New Map..."); }, QKeySequence::New),
          &QAction::triggered, this, &MainWindow::newMapWithDialog);
  connect(addMenuAction(
              file, [] { return tr("&Open..."); }, QKeySequence::Open),
          &QAction::triggered, this, &MainWindow::openWithDialog);
  m_recentMenu = addMenu(file, [] { return tr("Open &Recent"); });
  connect(addMenuAction(file, [] { return tr("Open &Default Map"); }), &QAction::triggered, this,
          [this] {
            if (maybeSave())
              openDefaultMap();
          });
  addExampleMenu(addMenu(file, [] { return tr("Open &Example"); }), [this](const QString& path) {
    if (maybeSave())
      openFileInBackground(path);
  });
  file->addSeparator();
  file->addAction(m_saveAction);
  connect(addMenuAction(
              file, [] { return tr("Save &As..."); }, QKeySequence::SaveAs),
          &QAction::triggered, this, &MainWindow::saveAsWithDialog);
  file->addSeparator();
  connect(addMenuAction(file, [] { return tr("Export &Path..."); }), &QAction::triggered, this,
          &MainWindow::exportPathWithDialog);
  connect(addMenuAction(file, [] { return tr("Export &Image..."); }), &QAction::triggered, this,
          &MainWindow::exportCanvasWithDialog);
  connect(addMenuAction(file, [] { return tr("Export &View..."); }), &QAction::triggered, this,
          &MainWindow::exportFillViewWithDialog);
  connect(addMenuAction(file, [] { return tr("Export &Animation..."); }), &QAction::triggered, this,
          &MainWindow::exportFillAnimationWithDialog);
  file->addSeparator();
  connect(addMenuAction(
              file, [] { return tr("&Quit"); }, QKeySequence::Quit),
          &QAction::triggered, this, &QWidget::close);

  QMenu* edit = addMenu(nullptr, [] { return tr("&Edit"); });
  QAction* undo = createUndoRedoAction(true);
  QAction* redo = createUndoRedoAction(false);
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  connect(addMenuAction(edit, [] { return tr("Re&size Map..."); }), &QAction::triggered, this,
          &MainWindow::resizeMapWithDialog);
  connect(addMenuAction(edit, [] { return tr("&Clear Map"); }), &QAction::triggered, m_document,
          &MapDocument::clearMap);
  connect(addMenuAction(edit, [] { return tr("Geodetic &Datum..."); }), &QAction::triggered, this,
          &MainWindow::editDatumWithDialog);
  edit->addSeparator();
  auto* smaller = addMenuAction(
      edit, [] { return tr("Smaller Brush"); }, QKeySequence(Qt::Key_BracketLeft));
  connect(smaller, &QAction::triggered, this,
          [this] { setBrushSize(std::max(1, m_toolSettings->brushSize - 1)); });
  auto* larger = addMenuAction(
      edit, [] { return tr("Larger Brush"); }, QKeySequence(Qt::Key_BracketRight));
  connect(larger, &QAction::triggered, this,
          [this] { setBrushSize(std::min(64, m_toolSettings->brushSize + 1)); });

  QMenu* tools = addMenu(nullptr, [] { return tr("&Tools"); });
  tools->addActions(m_toolGroup->actions());

  m_viewMenu = addMenu(nullptr, [] { return tr("&View"); });
  connect(addMenuAction(
              m_viewMenu, [] { return tr("Zoom &In"); }, QKeySequence::ZoomIn),
          &QAction::triggered, this, [this] { m_canvas->setZoom(m_canvas->zoom() * 1.25); });
  connect(addMenuAction(
              m_viewMenu, [] { return tr("Zoom &Out"); }, QKeySequence::ZoomOut),
          &QAction::triggered, this, [this] { m_canvas->setZoom(m_canvas->zoom() / 1.25); });
  connect(addMenuAction(
              m_viewMenu, [] { return tr("&Fit to Window"); }, QKeySequence(Qt::CTRL | Qt::Key_0)),
          &QAction::triggered, m_canvas, &MapCanvas::fitToWindow);
  connect(
      addMenuAction(
          m_viewMenu, [] { return tr("&Actual Size (1:1)"); }, QKeySequence(Qt::CTRL | Qt::Key_1)),
      &QAction::triggered, m_canvas, &MapCanvas::actualSize);
  m_viewMenu->addSeparator();
  QAction* pixelGrid = addMenuAction(
      m_viewMenu, [] { return tr("&Pixel Grid"); }, QKeySequence(Qt::CTRL | Qt::Key_G));
  pixelGrid->setObjectName(QStringLiteral("pixelGrid"));
  m_texts.bind([pixelGrid] {
    pixelGrid->setToolTip(withKeys(tr("Show the map's pixels as a grid when zoomed in"),
                                   pixelGrid->shortcut()));
  });
  pixelGrid->setCheckable(true);
  pixelGrid->setChecked(m_canvas->pixelGridVisible());
  connect(pixelGrid, &QAction::toggled, m_canvas, &MapCanvas::setPixelGridVisible);
  QAction* blockGrid = addMenuAction(
      m_viewMenu, [] { return tr("&Block Grid"); }, QKeySequence(Qt::CTRL | Qt::Key_B));
  blockGrid->setObjectName(QStringLiteral("blockGrid"));
  m_texts.bind([blockGrid] {
    blockGrid->setToolTip(withKeys(
        tr("Show the planner's blocks: the grid the field is averaged over"), blockGrid->shortcut()));
  });
  blockGrid->setCheckable(true);
  blockGrid->setChecked(m_canvas->blockGridVisible());
  connect(blockGrid, &QAction::toggled, m_canvas, &MapCanvas::setBlockGridVisible);
  m_viewMenu->addSeparator();

  QMenu* planMenu = addMenu(nullptr, [] { return tr("&Plan"); });
  planMenu->addAction(m_planAction);
  planMenu->addAction(m_cancelAction);
  planMenu->addAction(m_liveAction);

  QToolBar* bar = addToolBar(QString());
  m_texts.bind([bar] { bar->setWindowTitle(tr("Main")); });
  bar->setObjectName(QStringLiteral("mainToolBar"));
  bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  bar->addAction(undo);
  bar->addAction(redo);
  bar->addSeparator();
  bar->addAction(m_planAction);
  bar->addAction(m_cancelAction);
  bar->addAction(m_liveAction);
  bar->addSeparator();
  bar->addAction(pixelGrid);
  bar->addAction(blockGrid);
  // Undo and Redo show their icon only (the command in the tooltip): the toolbar does not shift
  // when the text of the edit to undo changes.
  for (QAction* action : {undo, redo})
    if (auto* button = qobject_cast<QToolButton*>(bar->widgetForAction(action)))
      button->setToolButtonStyle(Qt::ToolButtonIconOnly);
  createEmergencyStopButton();
  m_viewMenu->addAction(bar->toggleViewAction());
  for (QDockWidget* dock : findChildren<QDockWidget*>()) {
    QAction* toggle = dock->toggleViewAction();
    m_viewMenu->addAction(toggle);
    // A dock opened from the View menu comes to the front of its tab group: opened behind
    // another dock's tab, nothing would seem to happen.
    connect(toggle, &QAction::triggered, dock, [dock](bool shown) {
      if (shown)
        dock->raise();
    });
  }
  m_viewMenu->addSeparator();
  createLanguageMenu(addMenu(m_viewMenu, [] { return tr("&Language"); }));
  createHelpMenu();
  updateRecentMenu();
  // Right to left, the shortcuts still read as the platform writes them.
  auto* style = new MenuShortcutStyle;
  style->setParent(this);
  for (QMenu* menu : menuBar()->findChildren<QMenu*>())
    menu->setStyle(style);
}

// The Emergency Stop in the menu bar's corner: in view at any window width and in every language
// (a toolbar's last button goes into its overflow menu when the window is narrow), whether or not
// the Robot dock is open. Its shortcut works everywhere in the window, the menu bar hidden or not.
void MainWindow::createEmergencyStopButton() {
  QAction* emergency = m_robotPanel->emergencyStopAction();
  addAction(emergency);
  auto* button = new QToolButton(menuBar());
  button->setObjectName(QStringLiteral("emergencyToolButton"));
  button->setDefaultAction(emergency);
  button->setToolButtonStyle(Qt::ToolButtonTextOnly);
  button->setStyleSheet(QStringLiteral(
      "QToolButton { background: #c62828; color: white; font-weight: bold; padding: 2px 10px;"
      " margin: 1px 2px; border-radius: 3px; }"
      " QToolButton:disabled { background: #d9a3a3; color: #f4e6e6; }"));
  menuBar()->setCornerWidget(button, Qt::TopRightCorner);
}

QAction* MainWindow::createUndoRedoAction(bool undo) {
  QUndoStack* stack = m_document->undoStack();
  auto* action = new QAction(this);
  action->setObjectName(undo ? QStringLiteral("undo") : QStringLiteral("redo"));
  action->setShortcuts(undo ? QKeySequence::keyBindings(QKeySequence::Undo) : redoKeys());
  connect(action, &QAction::triggered, stack, undo ? &QUndoStack::undo : &QUndoStack::redo);
  // Like QUndoStack::createUndoAction, but its prefix follows the language.
  auto update = [action, stack, undo] {
    const QString command = undo ? stack->undoText() : stack->redoText();
    const QString prefix = undo ? tr("&Undo") : tr("&Redo");
    action->setText(command.isEmpty() ? prefix : QStringLiteral("%1 %2").arg(prefix, command));
    action->setToolTip(withKeys(stripMnemonic(action->text()), action->shortcut()));
    action->setEnabled(undo ? stack->canUndo() : stack->canRedo());
  };
  connect(stack, undo ? &QUndoStack::undoTextChanged : &QUndoStack::redoTextChanged, action,
          update);
  connect(stack, undo ? &QUndoStack::canUndoChanged : &QUndoStack::canRedoChanged, action, update);
  m_texts.bind(update);
  return action;
}

void MainWindow::createLanguageMenu(QMenu* menu) {
  menu->setObjectName(QStringLiteral("languageMenu"));
  m_languageGroup = new QActionGroup(this);
  auto add = [this, menu](const QString& code, const TextFn& text) {
    QAction* action = addMenuAction(menu, text);
    action->setObjectName(QStringLiteral("language_") + (code.isEmpty() ? "system" : code));
    action->setCheckable(true);
    action->setData(code);
    m_languageGroup->addAction(action);
    connect(action, &QAction::triggered, this, [code] {
      setLanguage(code);
      storeLanguage(code);
    });
  };
  add(QString(), [] { return tr("System"); });
  menu->addSeparator();
  // Each language by its own name, so that it can be found whatever the window speaks now.
  for (const QString& code : offeredLanguages())
    add(code, [code] { return nativeLanguageName(code); });
  m_texts.bind([this] {
    for (QAction* action : m_languageGroup->actions())
      action->setChecked(action->data().toString() == chosenLanguage());
  });
}

void MainWindow::createHelpMenu() {
  QMenu* help = addMenu(nullptr, [] { return tr("&Help"); });
  QAction* shortcuts = addMenuAction(
      help, [] { return tr("&Keyboard Shortcuts"); }, QKeySequence::HelpContents);
  shortcuts->setObjectName(QStringLiteral("keyboardShortcuts"));
  connect(shortcuts, &QAction::triggered, this, [this] {
    ShortcutsDialog dialog(shortcutList(*this), this);
    dialog.exec();
  });
  help->addSeparator();
  QAction* about = addMenuAction(help, [] { return tr("&About Bulldozer Studio"); });
  about->setObjectName(QStringLiteral("about"));
  about->setMenuRole(QAction::AboutRole);
  connect(about, &QAction::triggered, this, [this] {
    AboutDialog dialog(this);
    dialog.exec();
  });
}

}  // namespace bd
