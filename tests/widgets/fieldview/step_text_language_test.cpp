// SPDX-License-Identifier: MIT
// Issue #26: the stepper's explanations (the fill's steps, the path construction's) are read in
// the language of the moment, their numbers in its digits.
#include <gtest/gtest.h>

#include <QApplication>
#include <QRegularExpression>

#include "widgets/fieldview/construction_step_text.h"
#include "widgets/fieldview/trace_step_text.h"
#include "widgets/mainwindow/translation.h"

namespace bd {
namespace {

class StepTextLanguage : public ::testing::Test {
 protected:
  void TearDown() override { setLanguage(QStringLiteral("en")); }
};

const QRegularExpression kWesternDigit(QStringLiteral("[0-9]"));
const QRegularExpression kArabicDigit(QStringLiteral("[\\x{0660}-\\x{0669}]"));

TEST_F(StepTextLanguage, ArabicStepsAreArabicWithArabicDigits) {
  FillEvent event;
  event.k = 3;
  event.block = 45;
  event.before = 40.6;
  event.after = 41.5;
  ConstructionRecord record;
  record.taut.ran = true;
  record.taut.moves = 4;
  record.taut.lengthBefore = 120.5;
  record.taut.lengthAfter = 110.25;
  ConstructionStep taut;
  taut.stage = ConstructionStage::Taut;

  setLanguage(QStringLiteral("en"));
  const QString fillEnglish = describeStep(&event, 3, 12);
  const QString tautEnglish = describeConstructionStep(record, taut, BlockLayout{});
  ASSERT_EQ(fillEnglish, QStringLiteral("Step 3 of 12: block 45 raised 40.6 -> 41.5"));
  ASSERT_TRUE(tautEnglish.startsWith(QStringLiteral("Taut path"))) << tautEnglish.toStdString();

  setLanguage(QStringLiteral("ar"));
  for (const QString& text :
       {describeStep(&event, 3, 12), describeConstructionStep(record, taut, BlockLayout{}),
        describeLeaders("gwo")}) {
    EXPECT_NE(text, fillEnglish);
    EXPECT_NE(text, tautEnglish);
    EXPECT_FALSE(text.contains(QRegularExpression(QStringLiteral("[A-Za-z]{3,}"))))
        << "English left: " << text.toStdString();
    EXPECT_FALSE(text.contains(kWesternDigit)) << text.toStdString();
  }
  EXPECT_TRUE(describeStep(&event, 3, 12).contains(kArabicDigit));

  setLanguage(QStringLiteral("de"));
  EXPECT_EQ(describeStep(&event, 3, 12).count(QStringLiteral("40,6")), 1);
}

// Issue #26: "->" reads backwards in a right-to-left line: the Arabic steps say "from ... to ..."
// in words (the descent's move from block to block, a detour's ends, a fill's raise).
TEST_F(StepTextLanguage, ArabicStepsSayFromAndToInWordsNotArrows) {
  ConstructionRecord record;
  DescentStep descent;
  descent.from = 12;
  descent.fromValue = 7.5;
  descent.to = 13;
  descent.neighbours = {{11, 9.0, true}, {13, 6.5, true}};
  record.descent.push_back(descent);
  DetourRecord detour;
  detour.from = {3.5, 4.5};
  detour.to = {20.5, 4.5};
  detour.keptStraight = true;
  record.detours.push_back(detour);
  FillEvent event;
  event.k = 1;
  event.block = 12;
  event.before = 7.5;
  event.after = 9.5;
  const ConstructionStep descentStep{ConstructionStage::Descent, 0, 0};
  const ConstructionStep detourStep{ConstructionStage::Detour, 0, 0};

  setLanguage(QStringLiteral("en"));
  ASSERT_TRUE(describeConstructionStep(record, descentStep, BlockLayout{}).contains("->"));
  ASSERT_TRUE(describeConstructionStep(record, detourStep, BlockLayout{}).contains("->"));
  setLanguage(QStringLiteral("ar"));
  const QString from = QStringLiteral("\u0645\u0646 ");  // "من ", from
  const QString to = QStringLiteral(" \u0625\u0644\u0649 ");  // " إلى ", to
  for (const QString& text : {describeConstructionStep(record, descentStep, BlockLayout{}),
                              describeConstructionStep(record, detourStep, BlockLayout{}),
                              describeStep(&event, 1, 4)}) {
    EXPECT_FALSE(text.contains(QStringLiteral("->"))) << text.toStdString();
    EXPECT_FALSE(text.contains(QChar(0x2192))) << text.toStdString();  // nor "→"
    EXPECT_TRUE(text.contains(from) && text.contains(to)) << text.toStdString();
  }
}

}  // namespace
}  // namespace bd
