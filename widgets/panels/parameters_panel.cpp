// SPDX-License-Identifier: MIT
#include "widgets/panels/parameters_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSpinBox>
#include <QVBoxLayout>
#include <climits>
#include <cmath>

#include "planner/registry/planner_registry.h"
#include "planner/tracking/robot_profile.h"
#include "widgets/common/parameter_names.h"
#include "widgets/document/document_robot.h"
#include "widgets/document/map_document.h"
#include "widgets/planning/planner_texts.h"

namespace bd {

namespace {

QString text(const std::string& s) {
  return QString::fromStdString(s);
}

QString tooltipOf(const ParameterSpec& spec) {
  // The key first: what the files and the command line call it (--block).
  QString tip = QStringLiteral("%1 (--%2): %3")
                    .arg(parameterDisplayName(spec.name), text(spec.name),
                         plannerText(spec.description));
  using T = ParameterSpec::Type;
  if (spec.type == T::Int || spec.type == T::Double)
    tip += QCoreApplication::translate("ParametersPanel", "\nRange %L1 to %L2, default %3")
               .arg(spec.minimum)
               .arg(spec.maximum)
               .arg(text(spec.defaultValue));
  else if (spec.type == T::Choice)
    tip += QCoreApplication::translate("ParametersPanel", "\nDefault %1")
               .arg(QStringLiteral("%1 (%2)").arg(choiceDisplayName(spec.name, spec.defaultValue),
                                                 text(spec.defaultValue)));
  else
    tip +=
        QCoreApplication::translate("ParametersPanel", "\nDefault %1").arg(text(spec.defaultValue));
  return tip;
}

int decimalsFor(const ParameterSpec& spec) {
  const double span = spec.maximum - spec.minimum;
  if (span <= 0)
    return 3;
  // At least 3: metres (the robot's radius, 0.25 m) need centimetres whatever the range.
  return std::clamp(static_cast<int>(3 - std::floor(std::log10(span))), 3, 6);
}

// The parameters' form scrolls up and down only: as wide as the form's minimum, with room for its
// vertical bar, so the panel never shows a horizontal scroll bar of its own (#26: German at
// 1024 x 768 had one under the editors); the editors grow into any width beyond that.
class FormScrollArea : public QScrollArea {
 public:
  explicit FormScrollArea(QWidget* parent) : QScrollArea(parent) {
    setWidgetResizable(true);
    setFrameShape(QFrame::NoFrame);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  }
  void setForm(QWidget* form) {
    setWidget(form);
    form->installEventFilter(this);
  }
  QSize minimumSizeHint() const override {
    QSize least = QScrollArea::minimumSizeHint();
    if (widget())
      least.setWidth(widget()->minimumSizeHint().width() +
                     verticalScrollBar()->sizeHint().width() + 2 * frameWidth());
    return least;
  }

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (watched == widget() && event->type() == QEvent::LayoutRequest)
      updateGeometry();  // new rows or another language: another minimum width
    return QScrollArea::eventFilter(watched, event);
  }
};

}  // namespace

ParametersPanel::ParametersPanel(MapDocument* document, QWidget* parent)
    : QWidget(parent), m_document(document) {
  auto* layout = new QVBoxLayout(this);
  auto* top = new QFormLayout;
  m_planner = new QComboBox(this);
  m_planner->setObjectName(QStringLiteral("plannerSelector"));
  for (const auto& name : plannerNames())
    m_planner->addItem(plannerDisplayName(name), text(name));
  auto* plannerLabel = new QLabel(this);
  top->addRow(plannerLabel, m_planner);
  m_robot = new QComboBox(this);
  m_robot->setObjectName(QStringLiteral("robotSelector"));
  m_robot->addItem(QString(), QStringLiteral("point"));
  for (const auto& name : robotProfileNames())
    m_robot->addItem(text(name), text(name));
  m_robot->addItem(QString(), QStringLiteral("custom"));
  auto* robotLabel = new QLabel(this);
  top->addRow(robotLabel, m_robot);
  connect(m_robot, &QComboBox::activated, this, &ParametersPanel::onRobotChosen);
  layout->addLayout(top);
  auto* scroll = new FormScrollArea(this);
  scroll->setObjectName(QStringLiteral("parameterScroll"));
  m_form = new QWidget(scroll);
  m_formLayout = new QFormLayout(m_form);
  m_formLayout->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  scroll->setForm(m_form);
  layout->addWidget(scroll, 1);
  auto* reset = new QPushButton(this);
  m_texts.bind([this, plannerLabel, robotLabel, reset] {
    plannerLabel->setText(tr("Planner"));
    for (int i = 0; i < m_planner->count(); ++i)
      m_planner->setItemText(i,
                             plannerDisplayName(m_planner->itemData(i).toString().toStdString()));
    robotLabel->setText(tr("Robot"));
    m_robot->setItemText(m_robot->findData(QStringLiteral("point")), tr("Point (the paper)"));
    if (const int p3dx = m_robot->findData(QStringLiteral("p3dx")); p3dx >= 0)
      m_robot->setItemText(p3dx, tr("Pioneer 3-DX"));
    m_robot->setItemText(m_robot->findData(QStringLiteral("custom")), tr("Custom"));
    m_robot->setToolTip(
        tr("The robot the path is planned and tracked for: its radius and the "
           "clearance kept beyond it (Custom: set robot-radius and clearance)"));
    reset->setText(tr("Reset to Defaults"));
  });
  layout->addWidget(reset);
  connect(reset, &QPushButton::clicked, this, &ParametersPanel::resetDefaults);
  connect(m_planner, &QComboBox::activated, this, &ParametersPanel::onPlannerChosen);
  connect(document, &MapDocument::parametersChanged, this, [this] {
    if (m_document->plannerName() != m_shownPlanner)
      rebuild();
    else
      refreshValues();
  });
  rebuild();
}

QWidget* ParametersPanel::editor(const std::string& name) const {
  auto it = m_editors.find(name);
  return it == m_editors.end() ? nullptr : it->second;
}

void ParametersPanel::rebuild() {
  m_updating = true;
  m_shownPlanner = m_document->plannerName();
  while (m_formLayout->rowCount() > 0)
    m_formLayout->removeRow(0);
  m_editors.clear();
  m_specs.clear();
  const int index = m_planner->findData(text(m_shownPlanner));
  if (index < 0 && !m_shownPlanner.empty())
    m_planner->addItem(plannerDisplayName(m_shownPlanner), text(m_shownPlanner));
  m_planner->setCurrentIndex(m_planner->findData(text(m_shownPlanner)));
  if (auto planner = makePlanner(m_shownPlanner)) {
    m_planner->setToolTip(plannerText(planner->description()));
    m_specs = planner->parameters();
  }
  using T = ParameterSpec::Type;
  for (const ParameterSpec& spec : m_specs) {
    QWidget* editor = nullptr;
    const std::string name = spec.name;
    auto commit = [this, name](const std::string& value) {
      if (!m_updating)
        m_document->changeParameter(name, value);
    };
    switch (spec.type) {
      case T::Int: {
        auto* box = new QSpinBox(m_form);
        // A QSpinBox holds an int: wider ranges (a 53-bit seed) are cut to what it can show.
        const double lo = std::clamp(std::ceil(spec.minimum), double(INT_MIN), double(INT_MAX));
        const double hi = std::clamp(std::floor(spec.maximum), double(INT_MIN), double(INT_MAX));
        box->setRange(static_cast<int>(lo), static_cast<int>(hi));
        box->setKeyboardTracking(false);
        connect(box, &QSpinBox::valueChanged, this, [commit](int v) { commit(std::to_string(v)); });
        editor = box;
        break;
      }
      case T::Double: {
        auto* box = new QDoubleSpinBox(m_form);
        box->setDecimals(decimalsFor(spec));
        box->setRange(spec.minimum, spec.maximum);
        box->setSingleStep(std::pow(
            10.0, std::floor(std::log10(std::max(1e-9, spec.maximum - spec.minimum))) - 1));
        box->setKeyboardTracking(false);
        connect(box, &QDoubleSpinBox::valueChanged, this,
                [commit](double v) { commit(QString::number(v, 'g', 10).toStdString()); });
        editor = box;
        break;
      }
      case T::Bool: {
        auto* box = new QCheckBox(m_form);
        connect(box, &QCheckBox::toggled, this, [commit](bool v) { commit(v ? "true" : "false"); });
        editor = box;
        break;
      }
      case T::Choice: {
        // Each choice by its name; the value the document keeps is the item's data ("paper").
        auto* box = new QComboBox(m_form);
        // A long name ("Durch freien Raum verbunden") must not widen the dock: it is elided.
        box->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        box->setMinimumContentsLength(10);
        for (const auto& c : spec.choices)
          box->addItem(choiceDisplayName(spec.name, c), text(c));
        connect(box, &QComboBox::currentIndexChanged, this, [box, commit](int index) {
          if (index >= 0)
            commit(box->itemData(index).toString().toStdString());
        });
        editor = box;
        break;
      }
    }
    editor->setObjectName(text(spec.name));
    editor->setToolTip(tooltipOf(spec));
    auto* label = new QLabel(parameterDisplayName(spec.name), m_form);
    label->setToolTip(tooltipOf(spec));
    m_formLayout->addRow(label, editor);
    m_editors[spec.name] = editor;
  }
  if (m_specs.empty())
    m_formLayout->addRow(new QLabel(m_shownPlanner.empty() ? tr("No planner is available.")
                                                           : tr("This planner has no parameters."),
                                    m_form));
  m_updating = false;
  refreshValues();
}

void ParametersPanel::refreshValues() {
  m_updating = true;
  using T = ParameterSpec::Type;
  for (const ParameterSpec& spec : m_specs) {
    const QString value = text(m_document->parameters().raw(spec.name).value_or(spec.defaultValue));
    QWidget* editor = m_editors[spec.name];
    switch (spec.type) {
      case T::Int:
        static_cast<QSpinBox*>(editor)->setValue(value.toInt());
        break;
      case T::Double:
        static_cast<QDoubleSpinBox*>(editor)->setValue(value.toDouble());
        break;
      case T::Bool:
        static_cast<QCheckBox*>(editor)->setChecked(value == QLatin1String("true") ||
                                                    value == QLatin1String("1"));
        break;
      case T::Choice:
        static_cast<QComboBox*>(editor)->setCurrentIndex(
            static_cast<QComboBox*>(editor)->findData(value));
        break;
    }
  }
  showRobot();
  m_updating = false;
}

void ParametersPanel::showRobot() {
  m_robot->setEnabled(findSpec(m_specs, "robot-radius") != nullptr);
  const DocumentRobot robot = robotOf(m_specs, m_document->parameters());
  m_robot->setCurrentIndex(m_robot->findData(robotKey(robot)));
}

void ParametersPanel::focusRobotSelector() {
  m_robot->setFocus(Qt::OtherFocusReason);
}

void ParametersPanel::onRobotChosen(int index) {
  const QString choice = m_robot->itemData(index).toString();
  if (choice == QLatin1String("custom")) {  // the radius and clearance editors decide
    if (QWidget* radius = editor("robot-radius"))
      radius->setFocus();
    return;
  }
  ParameterSet parameters = m_document->parameters();
  RobotProfile robot;
  if (const auto profile = findRobotProfile(choice.toStdString()))
    robot = *profile;  // else the point robot: radius and clearance 0
  applyRobot(robot, m_specs, parameters);
  m_document->changeRobot(parameters);
}

void ParametersPanel::onPlannerChosen(int index) {
  const std::string name = m_planner->itemData(index).toString().toStdString();
  if (name == m_document->plannerName())
    return;
  // Keep the values the new planner also knows (block size, seed, ...); drop the rest.
  std::map<std::string, std::string> kept;
  if (auto planner = makePlanner(name))
    for (const auto& spec : planner->parameters())
      if (auto v = m_document->parameters().raw(spec.name))
        kept[spec.name] = *v;
  m_document->changePlanner(name, ParameterSet(kept));
}

void ParametersPanel::resetDefaults() {
  m_document->changePlanner(m_document->plannerName(), ParameterSet());
}

void ParametersPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    m_texts.retranslate();
    rebuild();
  }
  QWidget::changeEvent(event);
}

}  // namespace bd
