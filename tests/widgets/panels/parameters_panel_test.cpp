// SPDX-License-Identifier: MIT
#include "widgets/panels/parameters_panel.h"

#include <gtest/gtest.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QSpinBox>

#include "planner/registry/planner_registry.h"
#include "widgets/common/parameter_names.h"
#include "widgets/document/map_document.h"

namespace bd {
namespace {

TEST(ParametersPanel, HasOneEditorPerSpecWithRangeDefaultAndTooltip) {
  MapDocument doc;
  doc.load(OccupancyGrid(20, 20), {1.5, 1.5}, {18.5, 18.5}, "bulldozer", {}, {});
  ParametersPanel panel(&doc);
  const auto specs = makePlanner("bulldozer")->parameters();
  ASSERT_FALSE(specs.empty());
  for (const ParameterSpec& spec : specs) {
    QWidget* editor = panel.editor(spec.name);
    ASSERT_NE(editor, nullptr) << spec.name;
    EXPECT_TRUE(editor->toolTip().contains(QString::fromStdString(spec.description))) << spec.name;
    EXPECT_TRUE(editor->toolTip().contains(QString::fromStdString(spec.defaultValue))) << spec.name;
    using T = ParameterSpec::Type;
    switch (spec.type) {
      case T::Int: {
        auto* box = qobject_cast<QSpinBox*>(editor);
        ASSERT_NE(box, nullptr) << spec.name;
        EXPECT_EQ(box->minimum(), static_cast<int>(spec.minimum)) << spec.name;
        EXPECT_EQ(box->value(), std::stoi(spec.defaultValue)) << spec.name;
        break;
      }
      case T::Double: {
        auto* box = qobject_cast<QDoubleSpinBox*>(editor);
        ASSERT_NE(box, nullptr) << spec.name;
        EXPECT_DOUBLE_EQ(box->minimum(), spec.minimum) << spec.name;
        EXPECT_DOUBLE_EQ(box->maximum(), spec.maximum) << spec.name;
        EXPECT_NEAR(box->value(), std::stod(spec.defaultValue), 1e-9) << spec.name;
        break;
      }
      case T::Bool:
        ASSERT_NE(qobject_cast<QCheckBox*>(editor), nullptr) << spec.name;
        EXPECT_EQ(qobject_cast<QCheckBox*>(editor)->isChecked(), spec.defaultValue == "true");
        break;
      case T::Choice: {
        auto* box = qobject_cast<QComboBox*>(editor);
        ASSERT_NE(box, nullptr) << spec.name;
        EXPECT_EQ(box->count(), static_cast<int>(spec.choices.size())) << spec.name;
        EXPECT_EQ(box->currentData().toString().toStdString(), spec.defaultValue) << spec.name;
        break;
      }
    }
  }
}

TEST(ParametersPanel, AnEditIsAnUndoableChangeParameterAndUndoUpdatesTheEditor) {
  MapDocument doc;
  doc.load(OccupancyGrid(20, 20), {1.5, 1.5}, {18.5, 18.5}, "bulldozer", {}, {});
  ParametersPanel panel(&doc);
  auto* block = qobject_cast<QSpinBox*>(panel.editor("block"));
  ASSERT_NE(block, nullptr);
  block->setValue(7);
  EXPECT_EQ(doc.parameters().raw("block").value_or(""), "7");
  EXPECT_EQ(doc.blockSize(), 7);
  auto* fill = qobject_cast<QComboBox*>(panel.editor("fill"));
  ASSERT_NE(fill, nullptr);
  fill->setCurrentIndex(fill->findData(QStringLiteral("flood")));
  EXPECT_EQ(doc.parameters().raw("fill").value_or(""), "flood");
  EXPECT_EQ(doc.undoStack()->count(), 2);
  doc.undoStack()->undo();
  doc.undoStack()->undo();
  EXPECT_EQ(block->value(), 10);
  EXPECT_EQ(fill->currentData().toString(), QStringLiteral("paper"));
  EXPECT_TRUE(doc.parameters().values().empty());
}

TEST(ParametersPanel, ChoosingAnotherPlannerRebuildsTheEditorsAndIsUndoable) {
  const auto names = plannerNames();
  ASSERT_GE(names.size(), 2u);
  MapDocument doc;
  doc.load(OccupancyGrid(20, 20), {1.5, 1.5}, {18.5, 18.5}, names[0], {}, {});
  ParametersPanel panel(&doc);
  auto* selector = panel.findChild<QComboBox*>(QStringLiteral("plannerSelector"));
  ASSERT_NE(selector, nullptr);
  EXPECT_EQ(selector->count(), static_cast<int>(names.size()));
  doc.changePlanner(names[1], {});
  EXPECT_EQ(selector->currentData().toString().toStdString(), names[1]);
  EXPECT_EQ(selector->currentText(), plannerDisplayName(names[1]));  // "A*", not "astar" (#26)
  for (const auto& spec : makePlanner(names[1])->parameters())
    EXPECT_NE(panel.editor(spec.name), nullptr);
  doc.undoStack()->undo();
  EXPECT_EQ(doc.plannerName(), names[0]);
  EXPECT_EQ(selector->currentData().toString().toStdString(), names[0]);
}

// Issue #11: the Robot selector sets the radius and the clearance in one undoable step, and shows
// Custom for values no robot has.
TEST(ParametersPanel, TheRobotSelectorIsOneUndoableChangeOfRadiusAndClearance) {
  MapDocument doc;
  doc.load(OccupancyGrid(20, 20), {1.5, 1.5}, {18.5, 18.5}, "bulldozer", {}, {});
  ParametersPanel panel(&doc);
  auto* robot = panel.findChild<QComboBox*>(QStringLiteral("robotSelector"));
  ASSERT_NE(robot, nullptr);
  EXPECT_EQ(robot->currentData().toString(), QStringLiteral("point"));
  const int p3dx = robot->findData(QStringLiteral("p3dx"));
  ASSERT_GE(p3dx, 0);
  robot->setCurrentIndex(p3dx);
  emit robot->activated(p3dx);
  EXPECT_EQ(doc.parameters().raw("robot-radius").value_or(""), "0.25");
  EXPECT_EQ(doc.parameters().raw("clearance").value_or(""), "0.1");
  EXPECT_EQ(doc.undoStack()->count(), 1);
  EXPECT_TRUE(doc.undoStack()->text(0).contains(QStringLiteral("Robot")));
  auto* radius = qobject_cast<QDoubleSpinBox*>(panel.editor("robot-radius"));
  ASSERT_NE(radius, nullptr);
  EXPECT_DOUBLE_EQ(radius->value(), 0.25);
  radius->setValue(0.3);  // a custom radius
  EXPECT_EQ(robot->currentData().toString(), QStringLiteral("custom"));
  doc.undoStack()->undo();
  EXPECT_EQ(robot->currentData().toString(), QStringLiteral("p3dx"));
  doc.undoStack()->undo();
  EXPECT_EQ(robot->currentData().toString(), QStringLiteral("point"));
  EXPECT_TRUE(doc.parameters().values().empty());
}

}  // namespace
}  // namespace bd
