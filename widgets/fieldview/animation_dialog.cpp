// SPDX-License-Identifier: MIT
#include "widgets/fieldview/animation_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QSpinBox>
#include <QStandardPaths>
#include <QVBoxLayout>
#include <algorithm>

#include "widgets/fieldview/field_view_3d.h"
#include "widgets/fieldview/fill_explorer.h"
#include "widgets/fieldview/fill_stepper.h"

namespace bd {

AnimationDialog::AnimationDialog(const FillExplorer& explorer, QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Export Animation"));
  const int count = explorer.stepper()->stepCount();
  m_tab = new QComboBox(this);
  const QStringList names = FillExplorer::tabNames();
  const QStringList titles = {tr("Blocks"), tr("Field 2-D"), tr("Field 3-D"),
                              tr("Path construction")};
  for (int i = 0; i < names.size(); ++i)
    m_tab->addItem(titles.value(i), names[i]);
  m_tab->setCurrentIndex(std::max(0, static_cast<int>(names.indexOf(explorer.currentViewName()))));
  if (!FieldView3D::platformSupports3D()) {  // no OpenGL: the 3-D view cannot be rendered
    m_tab->setItemData(2, 0, Qt::UserRole - 1);
    if (m_tab->currentIndex() == 2)
      m_tab->setCurrentIndex(0);
  }
  m_first = new QSpinBox(this);
  m_last = new QSpinBox(this);
  for (QSpinBox* box : {m_first, m_last})
    box->setRange(0, count);
  m_first->setValue(0);
  m_last->setValue(count);
  m_fps = new QSpinBox(this);
  m_fps->setRange(1, kMaxAnimationFps);
  m_fps->setValue(std::clamp(explorer.stepper()->speed(), 1, kMaxAnimationFps));
  m_fps->setSuffix(tr(" frames/s"));
  m_format = new QComboBox(this);
  m_format->addItem(tr("Animated GIF (.gif)"), QStringLiteral("gif"));
  m_format->addItem(tr("MP4 video (.mp4)"), QStringLiteral("mp4"));
  m_summary = new QLabel(this);
  m_summary->setWordWrap(true);

  auto* form = new QFormLayout;
  form->addRow(tr("View:"), m_tab);
  form->addRow(tr("From step:"), m_first);
  form->addRow(tr("To step:"), m_last);
  form->addRow(tr("Frame rate:"), m_fps);
  form->addRow(tr("Format:"), m_format);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("Export..."));
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(m_summary);
  layout->addWidget(buttons);
  // The range stays a range: moving one end past the other moves the other.
  connect(m_first, &QSpinBox::valueChanged, this, [this](int v) {
    if (m_last->value() < v)
      m_last->setValue(v);
    updateSummary();
  });
  connect(m_last, &QSpinBox::valueChanged, this, [this](int v) {
    if (m_first->value() > v)
      m_first->setValue(v);
    updateSummary();
  });
  connect(m_fps, &QSpinBox::valueChanged, this, &AnimationDialog::updateSummary);
  updateSummary();
}

void AnimationDialog::updateSummary() {
  const int frames = m_last->value() - m_first->value() + 1;
  m_summary->setText(tr("%1 frames, one per step with its caption: %2 s at %3 frames/s.")
                         .arg(frames)
                         .arg(static_cast<double>(frames) / m_fps->value(), 0, 'f', 1)
                         .arg(m_fps->value()));
}

AnimationRequest AnimationDialog::request() const {
  AnimationRequest r;
  r.tab = m_tab->currentData().toString();
  r.first = m_first->value();
  r.last = m_last->value();
  r.fps = m_fps->value();
  return r;
}

QString AnimationDialog::suffix() const {
  return m_format->currentData().toString();
}

void exportAnimationWithDialog(QWidget* parent, FillExplorer& explorer) {
  if (explorer.stepper()->stepCount() == 0 && explorer.scene().blocks.count() == 0) {
    QMessageBox::information(parent, AnimationDialog::tr("Export Animation"),
                             AnimationDialog::tr("Plan a map with the Bulldozer planner first: "
                                                 "the animation shows its fill step by step."));
    return;
  }
  AnimationDialog dialog(explorer, parent);
  if (dialog.exec() != QDialog::Accepted)
    return;
  AnimationRequest request = dialog.request();
  const QString suffix = dialog.suffix();
  const QString folder = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
  const QString filter = suffix == QLatin1String("gif")
                             ? AnimationDialog::tr("Animated GIF (*.gif)")
                             : AnimationDialog::tr("MP4 video (*.mp4)");
  QString file = QFileDialog::getSaveFileName(
      parent, AnimationDialog::tr("Export Animation"),
      QDir(folder.isEmpty() ? QDir::homePath() : folder)
          .filePath(QStringLiteral("fill-%1.%2").arg(request.tab, suffix)),
      filter);
  if (file.isEmpty())
    return;
  if (QFileInfo(file).suffix().toLower() != suffix)
    file += QLatin1Char('.') + suffix;
  request.file = file;
  const int total = request.last - request.first + 1;
  QProgressDialog progress(AnimationDialog::tr("Writing %1...").arg(QFileInfo(file).fileName()),
                           AnimationDialog::tr("Cancel"), 0, total, parent);
  progress.setWindowTitle(AnimationDialog::tr("Export Animation"));
  progress.setWindowModality(Qt::WindowModal);
  progress.setMinimumDuration(400);
  const AnimationResult result = exportAnimation(explorer, request, [&](int done, int all) {
    progress.setMaximum(all);
    progress.setValue(done);  // a modal progress dialog processes the events: Cancel is seen
    return !progress.wasCanceled();
  });
  progress.reset();
  if (!result.written && !result.cancelled)
    QMessageBox::warning(parent, AnimationDialog::tr("Cannot Export Animation"), result.problem);
}

}  // namespace bd
