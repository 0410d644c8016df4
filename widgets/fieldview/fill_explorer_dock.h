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
  // The Bulldozer run shown now (null before the first Bulldozer plan).
  const BulldozerArtifacts* shownArtifacts() const { return m_shown.get(); }

 protected:
  void changeEvent(QEvent* event) override;

 private:
  Retranslator m_texts;  // the texts that follow the language
  void refresh();

  FillExplorer* m_explorer = nullptr;
  QTimer m_debounce;
  std::optional<PlanResponse> m_pending;
  std::shared_ptr<const BulldozerArtifacts> m_shown;
};

// The scene of one Bulldozer plan (its map, goal and start, and its artifacts).
FillScene fillSceneOf(const PlanResponse& plan);

}  // namespace bd
