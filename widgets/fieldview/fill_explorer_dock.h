// SPDX-License-Identifier: MIT
// The FillExplorer as a dock of the main window: it follows the newest Bulldozer plan, shortly
// after the plans settle (live mode plans many times a second) and only while it is visible.
#pragma once

#include <QDockWidget>
#include <QTimer>
#include <memory>
#include <optional>

#include "widgets/fieldview/fill_scene.h"
#include "widgets/common/retranslator.h"
#include "widgets/planning/plan_request.h"

namespace bd {

class FillExplorer;

class FillExplorerDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit FillExplorerDock(QWidget* parent = nullptr);

  // The newest plan (any planner; only a Bulldozer plan carries a fill to show).
  void setPlan(const std::optional<PlanResponse>& plan);
  FillExplorer* explorer() const { return m_explorer; }
  // The snapshot shown now (null before the first Bulldozer plan).
  const FieldSnapshot* shownField() const { return m_shown.get(); }

 protected:
  void changeEvent(QEvent* event) override;

 private:
  Retranslator m_texts;  // the texts that follow the language
  void refresh();

  FillExplorer* m_explorer = nullptr;
  QTimer m_debounce;
  std::optional<PlanResponse> m_pending;
  std::shared_ptr<const FieldSnapshot> m_shown;
};

// The scene of one Bulldozer plan (its map, goal and start, and its field snapshot).
FillScene fillSceneOf(const PlanResponse& plan);

}  // namespace bd
