// SPDX-License-Identifier: MIT
// The window shows the planner library's descriptions through a catalogue the translators see:
// every planner's and every parameter's description must be listed there, and translated.
#include "widgets/planning/planner_texts.h"

#include <gtest/gtest.h>

#include <QApplication>

#include "planner/registry/planner_registry.h"
#include "widgets/mainwindow/translation.h"

namespace bd {
namespace {

std::vector<std::string> allDescriptions() {
  std::vector<std::string> texts;
  for (const auto& name : plannerNames()) {
    auto planner = makePlanner(name);
    texts.push_back(planner->description());
    for (const auto& spec : planner->parameters())
      texts.push_back(spec.description);
  }
  return texts;
}

TEST(PlannerTexts, EveryPlannerDescriptionIsListed) {
  const auto texts = allDescriptions();
  ASSERT_GT(texts.size(), 40u);
  for (const auto& text : texts)
    EXPECT_TRUE(isListedPlannerText(text)) << "not in widgets/planning/planner_texts.cpp: " << text;
  EXPECT_FALSE(isListedPlannerText("a sentence no planner says"));
}

TEST(PlannerTexts, TranslatedInEveryLanguage) {
  for (const QString& code : {QStringLiteral("de"), QStringLiteral("ar")}) {
    setLanguage(code);
    for (const auto& text : allDescriptions())
      EXPECT_NE(plannerText(text), QString::fromStdString(text))
          << code.toStdString() << ": " << text;
  }
  setLanguage(QStringLiteral("en"));
  for (const auto& text : allDescriptions())
    EXPECT_EQ(plannerText(text), QString::fromStdString(text));
  QApplication::processEvents();
}

}  // namespace
}  // namespace bd
