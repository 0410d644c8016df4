// SPDX-License-Identifier: MIT
// The Tools dock: one checkable button per tool (sharing the main window's actions) and the brush
// size.
#pragma once

#include <QList>
#include <QWidget>

#include "widgets/common/retranslator.h"

class QAction;
class QSpinBox;

namespace bd {

class ToolsPanel : public QWidget {
  Q_OBJECT

 public:
  ToolsPanel(const QList<QAction*>& toolActions, QWidget* parent = nullptr);
  int brushSize() const;
  void setBrushSize(int size);

 signals:
  void brushSizeChanged(int size);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  Retranslator m_texts;  // the texts that follow the language
  QSpinBox* m_brushSize;
};

}  // namespace bd
