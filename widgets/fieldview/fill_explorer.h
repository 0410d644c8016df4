// SPDX-License-Identifier: MIT
// One panel to watch the fill step by step: the stepper on top, below it the block figure, the
// 2-D heat map and the 3-D surface as tabs, all following the stepper.
#pragma once

#include <QWidget>

#include "widgets/fieldview/fill_scene.h"
#include "widgets/mainwindow/retranslator.h"

class QTabWidget;

namespace bd {

class BlockView;
class FieldView2D;
class FieldView3D;
class FillStepper;

class FillExplorer : public QWidget {
  Q_OBJECT

 public:
  explicit FillExplorer(QWidget* parent = nullptr);

  // Shows a new fill (at its last step).
  void setScene(const FillScene& scene);
  const FillScene& scene() const { return m_scene; }

  FillStepper* stepper() const { return m_stepper; }
  BlockView* blockView() const { return m_blocks; }
  FieldView2D* fieldView2D() const { return m_field2D; }
  FieldView3D* fieldView3D() const { return m_field3D; }
  QTabWidget* tabs() const { return m_tabs; }

 protected:
  void changeEvent(QEvent* event) override;

 private:
  Retranslator m_texts;  // the texts that follow the language
  void showStep(int k);

  FillScene m_scene;
  FillStepper* m_stepper = nullptr;
  QTabWidget* m_tabs = nullptr;
  BlockView* m_blocks = nullptr;
  FieldView2D* m_field2D = nullptr;
  FieldView3D* m_field3D = nullptr;
};

}  // namespace bd
