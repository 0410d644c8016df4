// SPDX-License-Identifier: MIT
#include "widgets/fieldview/fill_stepper.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLocale>
#include <QSlider>
#include <QSpinBox>
#include <QStyle>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <functional>

#include "widgets/common/text_numbers.h"
#include "widgets/fieldview/construction_step_text.h"

namespace bd {

FillStepper::FillStepper(QWidget* parent) : QWidget(parent) {
  // The keys work while the stepper has focus only: window-wide shortcuts would steal Space and
  // the arrows from the map canvas.
  auto button = [this](QStyle::StandardPixmap icon, const QKeySequence& key,
                       std::function<QString()> tip) {
    auto* b = new QToolButton(this);
    b->setIcon(style()->standardIcon(icon));
    b->setAutoRaise(true);
    b->setFocusPolicy(Qt::NoFocus);
    m_texts.bind([b, key, tip] {
      b->setToolTip(QStringLiteral("%1 (%2)").arg(tip(), key.toString(QKeySequence::NativeText)));
    });
    return b;
  };
  m_first = button(QStyle::SP_MediaSkipBackward, Qt::Key_Home,
                   [] { return tr("First step: before the fill"); });
  m_back = button(QStyle::SP_MediaSeekBackward, Qt::Key_Left, [] { return tr("Step back"); });
  m_play = button(QStyle::SP_MediaPlay, Qt::Key_Space, [] { return tr("Play / pause"); });
  m_forward = button(QStyle::SP_MediaSeekForward, Qt::Key_Right, [] { return tr("Step forward"); });
  m_last = button(QStyle::SP_MediaSkipForward, Qt::Key_End,
                  [] { return tr("Last step: the filled field, or the finished path"); });
  m_previousPhase = button(QStyle::SP_ArrowUp, Qt::Key_PageUp, [] { return tr("Previous phase"); });
  m_nextPhase = button(QStyle::SP_ArrowDown, Qt::Key_PageDown, [] {
    return tr(
        "Next phase: the filled field, the descent, the search in the blocks, the "
        "detours, the shortcuts");
  });
  setFocusPolicy(Qt::StrongFocus);
  m_slider = new QSlider(Qt::Horizontal, this);
  m_slider->setRange(0, 0);
  m_slider->setPageStep(10);
  m_speed = new QSpinBox(this);
  m_speed->setRange(1, 200);
  m_speed->setValue(4);
  m_texts.bind([this] {
    m_slider->setToolTip(
        tr("The step: 0 is the field before the fill; the fill's steps come first, then the "
           "path's construction (descent, the search in each block, detours, shortcuts).\n"
           "Keys, wherever the focus is in this panel: Left / Right a step, Home / End the first "
           "/ last, Page Up / Page Down the previous / next phase, Ctrl+Left / Ctrl+Right the "
           "previous / next block (past a search's rounds)."));
    m_speed->setSuffix(tr(" steps/s"));
    m_speed->setToolTip(tr("How fast Play walks through the steps"));
  });
  m_label = new QLabel(this);
  m_label->setTextInteractionFlags(Qt::TextSelectableByMouse);
  m_label->setWordWrap(true);  // the literal ramp's cycle sentence must not widen the window
  m_timer = new QTimer(this);

  auto* row = new QHBoxLayout;
  row->setContentsMargins(0, 0, 0, 0);
  for (QToolButton* b : {m_first, m_back, m_play, m_forward, m_last, m_previousPhase, m_nextPhase})
    row->addWidget(b);
  row->addWidget(m_slider, 1);
  row->addWidget(m_speed);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 2, 4, 2);
  layout->addLayout(row);
  layout->addWidget(m_label);

  connect(m_first, &QToolButton::clicked, this, &FillStepper::first);
  connect(m_back, &QToolButton::clicked, this, &FillStepper::back);
  connect(m_play, &QToolButton::clicked, this, &FillStepper::togglePlay);
  connect(m_forward, &QToolButton::clicked, this, &FillStepper::forward);
  connect(m_last, &QToolButton::clicked, this, &FillStepper::last);
  connect(m_previousPhase, &QToolButton::clicked, this, &FillStepper::previousPhase);
  connect(m_nextPhase, &QToolButton::clicked, this, &FillStepper::nextPhase);
  connect(m_slider, &QSlider::valueChanged, this, &FillStepper::setStep);
  connect(m_speed, &QSpinBox::valueChanged, this,
          [this](int v) { m_timer->setInterval(1000 / std::max(1, v)); });
  connect(m_timer, &QTimer::timeout, this, [this] {
    if (step() >= stepCount() - 1)
      m_timer->stop();  // stops on the last step, not a tick later
    forward();
    refresh();
  });
  m_timer->setInterval(1000 / m_speed->value());
  refresh();
}

void FillStepper::setTrace(const std::vector<double>& initialValues, const FillResult& fill,
                           const BlockLayout& layout,
                           const std::optional<ConstructionRecord>& construction) {
  m_layout = layout;
  m_cycle = fill.cycle;
  pause();
  m_cursor = TraceCursor(initialValues, fill.trace);
  m_construction = construction;
  m_steps = construction ? constructionSteps(*construction) : std::vector<ConstructionStep>{};
  m_step = 0;  // a lesson starts before the fill; End shows the result
  m_phaseStops = {0, fillStepCount()};
  for (std::size_t i = 0; i < m_steps.size(); ++i)
    if (i == 0 || m_steps[i].stage != m_steps[i - 1].stage)
      m_phaseStops.push_back(fillStepCount() + 1 + static_cast<int>(i));
  m_phaseStops.push_back(stepCount());
  std::sort(m_phaseStops.begin(), m_phaseStops.end());
  m_phaseStops.erase(std::unique(m_phaseStops.begin(), m_phaseStops.end()), m_phaseStops.end());
  refresh();
  emit stepChanged(m_step);
}

std::optional<ConstructionStep> FillStepper::constructionStep() const {
  const int k = m_step - fillStepCount() - 1;
  if (k < 0 || k >= static_cast<int>(m_steps.size()))
    return std::nullopt;
  return m_steps[k];
}

QString FillStepper::text() const {
  return m_label->text();
}

bool FillStepper::isPlaying() const {
  return m_timer->isActive();
}

int FillStepper::speed() const {
  return m_speed->value();
}

void FillStepper::setSpeed(int stepsPerSecond) {
  m_speed->setValue(stepsPerSecond);
}

void FillStepper::setStep(int k) {
  const int before = m_step;
  m_step = std::clamp(k, 0, stepCount());
  m_cursor.setStep(std::min(m_step, fillStepCount()));
  if (m_step == before) {
    refresh();  // keeps the slider on a clamped value
    return;
  }
  refresh();
  emit stepChanged(m_step);
}

void FillStepper::play() {
  if (stepCount() == 0)
    return;
  if (step() >= stepCount())
    setStep(0);  // play from the start when at the end
  m_timer->start();
  refresh();
}

void FillStepper::pause() {
  m_timer->stop();
  refresh();
}

void FillStepper::togglePlay() {
  if (isPlaying()) {
    pause();
  } else {
    play();
  }
}

void FillStepper::nextPhase() {
  const auto next = std::upper_bound(m_phaseStops.begin(), m_phaseStops.end(), step());
  setStep(next == m_phaseStops.end() ? stepCount() : *next);
}

void FillStepper::previousPhase() {
  const auto at = std::lower_bound(m_phaseStops.begin(), m_phaseStops.end(), step());
  setStep(at == m_phaseStops.begin() ? 0 : *(at - 1));
}

long long FillStepper::blockKeyOf(int k) const {
  if (k <= 0)
    return -1;
  if (k <= fillStepCount()) {
    const FillEvent* e = m_cursor.event(k);
    return e ? e->block : 0;
  }
  const ConstructionStep& c = m_steps[k - fillStepCount() - 1];
  return (static_cast<long long>(c.stage) + 1) << 32 | static_cast<unsigned>(c.item);
}

void FillStepper::nextBlock() {
  const long long key = blockKeyOf(step());
  int k = step() + 1;
  while (k < stepCount() && blockKeyOf(k) == key)
    ++k;
  setStep(k);
}

void FillStepper::previousBlock() {
  int k = step();
  if (k <= 0)
    return;
  // The first step of this block's run; when already there, of the previous block's.
  auto runStart = [this](int at) {
    const long long key = blockKeyOf(at);
    while (at > 1 && blockKeyOf(at - 1) == key)
      --at;
    return at;
  };
  const int start = runStart(k);
  setStep(start < k ? start : runStart(k - 1));
}

bool FillStepper::handleKey(int key, Qt::KeyboardModifiers modifiers) {
  const bool ctrl = modifiers & Qt::ControlModifier;
  switch (key) {
    case Qt::Key_Home:
      first();
      return true;
    case Qt::Key_Left:
      ctrl ? previousBlock() : back();
      return true;
    case Qt::Key_Space:
      togglePlay();
      return true;
    case Qt::Key_Right:
      ctrl ? nextBlock() : forward();
      return true;
    case Qt::Key_End:
      last();
      return true;
    case Qt::Key_PageUp:
      previousPhase();
      return true;
    case Qt::Key_PageDown:
      nextPhase();
      return true;
    default:
      return false;
  }
}

void FillStepper::keyPressEvent(QKeyEvent* event) {
  if (!handleKey(event->key(), event->modifiers())) {
    QWidget::keyPressEvent(event);
    return;
  }
  event->accept();
}

void FillStepper::refresh() {
  const int n = stepCount();
  const int k = step();
  {
    const QSignalBlocker block(m_slider);
    m_slider->setRange(0, n);
    m_slider->setValue(k);
  }
  m_first->setEnabled(k > 0);
  m_back->setEnabled(k > 0);
  m_forward->setEnabled(k < n);
  m_last->setEnabled(k < n);
  m_previousPhase->setEnabled(k > 0);
  m_nextPhase->setEnabled(k < n);
  m_play->setEnabled(n > 0);
  m_play->setIcon(
      style()->standardIcon(isPlaying() ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
  if (const auto c = constructionStep()) {
    m_label->setText(tr("Path step %1 of %2: %3")
                         .arg(textNumber(k - fillStepCount()),
                              textNumber(static_cast<qlonglong>(m_steps.size())),
                              describeConstructionStep(*m_construction, *c, m_layout)));
    return;
  }
  const FillEvent* event = m_cursor.event(m_cursor.step());
  const int block =
      event && m_layout.containsNode(event->block) ? m_layout.blockOf(event->block) : 0;
  QString text = describeStep(m_cursor, block);
  if (m_cycle && k == fillStepCount()) {
    const int cycling =
        m_layout.containsNode(m_cycle->block) ? m_layout.blockOf(m_cycle->block) : m_cycle->block;
    text += QStringLiteral("\n") + describeCycle(*m_cycle, cycling);
  }
  m_label->setText(text);
}

void FillStepper::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    m_texts.retranslate();
    refresh();
  }
  QWidget::changeEvent(event);
}

}  // namespace bd
