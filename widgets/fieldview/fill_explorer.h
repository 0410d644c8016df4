// SPDX-License-Identifier: MIT
// One panel to watch the method step by step: the stepper on top, below it the block figure, the
// 2-D heat map, the 3-D surface and the path's construction (the search inside a block, the
// detours and shortcuts on the map) as tabs, all following the stepper. A construction step
// brings its tab forward: the descent on the blocks, the rest on the construction tab.
#pragma once

#include <QImage>
#include <QStringList>
#include <QWidget>
#include <optional>

#include "planner/bulldozer/construction_steps.h"

#include "widgets/fieldview/fill_scene.h"
#include "widgets/common/retranslator.h"

class QStackedWidget;
class QTabWidget;

namespace bd {

class BlockSearchView;
class BlockView;
class FieldView2D;
class FieldView3D;
class FillStepper;
class PathConstructionView;

class FillExplorer : public QWidget {
  Q_OBJECT

 public:
  explicit FillExplorer(QWidget* parent = nullptr);

  // Shows a new fill, at step 0 (before the fill).
  void setScene(const FillScene& scene);
  const FillScene& scene() const { return m_scene; }

  FillStepper* stepper() const { return m_stepper; }
  BlockView* blockView() const { return m_blocks; }
  FieldView2D* fieldView2D() const { return m_field2D; }
  FieldView3D* fieldView3D() const { return m_field3D; }
  BlockSearchView* blockSearchView() const { return m_search; }
  PathConstructionView* pathView() const { return m_path; }
  QTabWidget* tabs() const { return m_tabs; }
  static constexpr int kConstructionTab = 3;
  // The tabs by name ("blocks", "field2d", "field3d", "construction"): shows it, false for
  // another name.
  static QStringList tabNames();
  bool showTab(const QString& name);
  // Exports the current tab's view (File > Export View); the problem, empty on success.
  QString exportCurrentView(const QString& file);
  QString currentViewName() const;
  // The current tab's view as on screen (the 3-D surface included).
  QImage grabCurrentView();
  // The current tab's page alone, without the stepper and the tab bar (the animation's frames).
  QImage grabTabView();

 protected:
  void changeEvent(QEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;  // keys a child left: the stepper's

 private:
  Retranslator m_texts;  // the texts that follow the language
  void showStep(int k);
  void followStep(int k);
  void installStepperKeys();
  void showConstructionStep(const ConstructionStep& step);

  FillScene m_scene;
  FillStepper* m_stepper = nullptr;
  QTabWidget* m_tabs = nullptr;
  BlockView* m_blocks = nullptr;
  FieldView2D* m_field2D = nullptr;
  FieldView3D* m_field3D = nullptr;
  QStackedWidget* m_construction = nullptr;  // the search view or the path view
  BlockSearchView* m_search = nullptr;
  PathConstructionView* m_path = nullptr;
  int m_shownSearch = -1;  // the search loaded into m_search
  int m_longestSearch = 0;  // the most rounds of any search: the convergence plot's x axis
  std::optional<ConstructionStage> m_lastStage;
};

}  // namespace bd
