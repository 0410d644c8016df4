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

}  // namespace
}  // namespace bd
