// SPDX-License-Identifier: MIT
// The ComparePanel as a dock of the main window (objectName "compareDock", View menu).
#pragma once

#include <QDockWidget>

#include "widgets/common/retranslator.h"
#include "widgets/planning/plan_worker.h"

namespace bd {

class ComparePanel;
class MapCanvas;
class MapDocument;
class Prompter;

class CompareDock : public QDockWidget {
  Q_OBJECT

 public:
  CompareDock(MapDocument* document, MapCanvas* canvas, Prompter* prompter,
              PlanWorker::Factory factory = {}, QWidget* parent = nullptr);

  ComparePanel* panel() const { return m_panel; }

 protected:
  void changeEvent(QEvent* event) override;

 private:
  Retranslator m_texts;
  ComparePanel* m_panel = nullptr;
};

}  // namespace bd
