// SPDX-License-Identifier: MIT
// File > Export Animation...: which view, which steps, the frame rate and GIF or MP4; then the
// file, and the export driven step by step under a progress dialog that can cancel it.
#pragma once

#include <QDialog>

#include "widgets/fieldview/animation_export.h"

class QComboBox;
class QLabel;
class QSpinBox;

namespace bd {

class FillExplorer;

class AnimationDialog : public QDialog {
  Q_OBJECT

 public:
  AnimationDialog(const FillExplorer& explorer, QWidget* parent = nullptr);
  // The choices (the file left empty).
  AnimationRequest request() const;
  QString suffix() const;  // "gif" or "mp4"

 private:
  void updateSummary();
  QComboBox* m_tab = nullptr;
  QSpinBox* m_first = nullptr;
  QSpinBox* m_last = nullptr;
  QSpinBox* m_fps = nullptr;
  QComboBox* m_format = nullptr;
  QLabel* m_summary = nullptr;
};

// Asks (the dialog, then the file) and writes the animation with a cancellable progress dialog;
// a problem is shown in a message box.
void exportAnimationWithDialog(QWidget* parent, FillExplorer& explorer);

}  // namespace bd
