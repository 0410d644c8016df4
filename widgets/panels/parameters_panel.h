// SPDX-License-Identifier: MIT
// The Parameters dock, generated from the planner's ParameterSpecs: a spin box per number (range,
// default and description in the tooltip), a combo box per choice, a check box per flag, and the
// planner and robot selectors on top (a robot sets robot-radius and clearance; Custom leaves them
// to their editors). Every change goes to the document as an undoable ChangeParameter.
#pragma once

#include <QWidget>
#include <map>
#include <string>

#include "planner/core/parameters.h"
#include "widgets/common/retranslator.h"

class QComboBox;
class QFormLayout;

namespace bd {

class MapDocument;

class ParametersPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ParametersPanel(MapDocument* document, QWidget* parent = nullptr);

  // The editor of one parameter (for tests), or nullptr.
  QWidget* editor(const std::string& name) const;
  // Gives the Robot selector the keyboard focus (the Robot panel's Change...).
  void focusRobotSelector();

 protected:
  void changeEvent(QEvent* event) override;

 private:
  Retranslator m_texts;  // the texts that follow the language
  void rebuild();        // the planner changed: new specs, new editors
  void refreshValues();  // the values changed: show them
  void onPlannerChosen(int index);
  void onRobotChosen(int index);
  void showRobot();  // the robot the values describe: point, a profile, or custom
  void resetDefaults();

  MapDocument* m_document;
  QComboBox* m_planner;
  QComboBox* m_robot;
  QWidget* m_form = nullptr;
  QFormLayout* m_formLayout = nullptr;
  std::string m_shownPlanner;
  ParameterSpecs m_specs;
  std::map<std::string, QWidget*> m_editors;
  bool m_updating = false;
};

}  // namespace bd
