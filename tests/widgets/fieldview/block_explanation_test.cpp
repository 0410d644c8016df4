// SPDX-License-Identifier: MIT
// The block view's tooltip / click text: a block's neighbours with their values and whether it is
// a local minimum, checked against a verdict computed here from the fill's definition
// (planner/fill/fill.h: passable, not the goal's, no strictly lower enterable neighbour).
#include <gtest/gtest.h>

#include <QMouseEvent>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTest>

#include "tests/widgets/fieldview/fieldview_fixture.h"
#include "tests/widgets/fieldview/independent_descent.h"
#include "widgets/fieldview/block_view.h"
#include "widgets/mainwindow/translation.h"

namespace bd {
namespace {

QString valueText(double v) {
  return QString::number(v, 'f', 1);
}

struct Verdict {
  bool minimum = false;
  int lowest = 0;  // the lowest enterable neighbour when it is lower
};

Verdict verdictOf(const FillScene& scene, const std::vector<double>& values, int id) {
  auto enterable = [&](int n) {
    return scene.blocks.passable[n - 1] != 0 || n == scene.blocks.goalBlock;
  };
  Verdict v;
  if (id == scene.blocks.goalBlock || !enterable(id))
    return v;
  for (int n : testing::paperNeighbours(10, 10, id))
    if (enterable(n) && values[n - 1] < values[id - 1] &&
        (!v.lowest || values[n - 1] < values[v.lowest - 1]))
      v.lowest = n;
  v.minimum = v.lowest == 0;
  return v;
}

TEST(BlockExplanation, NamesTheNeighboursAndTheRightVerdictForEveryBlock) {
  const FillScene scene = testing::uScene();
  BlockView view;
  testing::setUpBlockView(view, scene, {520, 560}, scene.blockValues);
  int minima = 0, notMinima = 0;
  for (int id = 1; id <= 100; ++id) {
    const QString text = view.explanation(id);
    ASSERT_TRUE(text.startsWith(
        QStringLiteral("Block %1: %2").arg(id).arg(valueText(scene.blockValues[id - 1]))))
        << text.toStdString();
    for (int n : testing::paperNeighbours(10, 10, id))
      EXPECT_TRUE(
          text.contains(QStringLiteral("%1 (%2)").arg(n).arg(valueText(scene.blockValues[n - 1]))))
          << id << ": " << text.toStdString();
    const Verdict v = verdictOf(scene, scene.blockValues, id);
    if (v.minimum) {
      ++minima;
      EXPECT_TRUE(text.contains(QStringLiteral("A local minimum"))) << text.toStdString();
    } else {
      ++notMinima;
      EXPECT_TRUE(text.contains(QStringLiteral("Not a local minimum"))) << text.toStdString();
      if (v.lowest) {
        EXPECT_TRUE(text.contains(QStringLiteral("neighbour %1 is lower").arg(v.lowest)))
            << text.toStdString();
      }
    }
  }
  EXPECT_GT(minima, 0);  // the U's trap at least
  EXPECT_GT(notMinima, 50);
  EXPECT_TRUE(view.explanation(1).contains(QStringLiteral("impassable")));
  EXPECT_TRUE(view.explanation(85).contains(QStringLiteral("goal's block")));
}

TEST(BlockExplanation, AClickSelectsTheBlockAndExplainsIt) {
  const FillScene scene = testing::uScene();
  BlockView view;
  testing::setUpBlockView(view, scene, {520, 560}, scene.fill.values);
  view.show();
  QSignalSpy explained(&view, &BlockView::blockExplained);
  const int id = 46;
  QTest::mouseClick(&view, Qt::LeftButton, {}, view.blockRect(id).center().toPoint());
  ASSERT_EQ(explained.count(), 1);
  EXPECT_EQ(explained.at(0).at(0).toInt(), id);
  EXPECT_EQ(view.selectedNode(), id);
  const QString text = explained.at(0).at(1).toString();
  EXPECT_EQ(text, view.selectedText());
  const Verdict v = verdictOf(scene, scene.fill.values, id);
  EXPECT_EQ(text.contains(QStringLiteral("A local minimum")), v.minimum) << text.toStdString();
  // A second click clears it.
  QTest::mouseClick(&view, Qt::LeftButton, {}, view.blockRect(id).center().toPoint());
  EXPECT_EQ(view.selectedNode(), 0);
  EXPECT_TRUE(view.selectedText().isEmpty());
}

// Issue #26: the Blocks view's sentences (the descent line under it, a block's explanation) are
// read in the language of the moment, their numbers in its digits, as the step texts are.
TEST(BlockExplanation, InArabicTheSentencesUseArabicDigits) {
  const FillScene scene = testing::uScene();
  BlockView view;
  testing::setUpBlockView(view, scene, {520, 560}, scene.blockValues);
  view.setDescentStart(5);
  ASSERT_TRUE(view.descentText().contains(QStringLiteral("block 5")))
      << view.descentText().toStdString();
  setLanguage(QStringLiteral("ar"));
  const QRegularExpression western(QStringLiteral("[0-9]"));
  const QRegularExpression arabic(QStringLiteral("[\\x{0660}-\\x{0669}]"));
  const QStringList texts = {view.descentText(), view.explanation(45), view.explanation(85)};
  setLanguage(QStringLiteral("en"));
  for (const QString& text : texts) {
    EXPECT_FALSE(text.contains(western)) << text.toStdString();
    EXPECT_TRUE(text.contains(arabic)) << text.toStdString();
  }
}

}  // namespace
}  // namespace bd
