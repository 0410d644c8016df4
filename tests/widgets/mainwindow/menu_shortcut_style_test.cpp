// SPDX-License-Identifier: MIT
// Issue #26: in a right-to-left menu a shortcut reads as the platform writes it ("Ctrl++"), not
// turned round by the bidirectional algorithm ("++Ctrl"): MenuShortcutStyle draws the item as its
// base style draws the keys isolated left to right.
#include "widgets/mainwindow/menu_shortcut_style.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QImage>
#include <QPainter>
#include <QStyleFactory>
#include <QStyleOptionMenuItem>
#include <memory>

namespace bd {
namespace {

QImage drawItem(const QStyle& style, const QString& text) {
  QStyleOptionMenuItem option;
  option.rect = QRect(0, 0, 320, 28);
  option.direction = Qt::RightToLeft;
  option.state = QStyle::State_Enabled;
  option.menuItemType = QStyleOptionMenuItem::Normal;
  option.text = text;
  option.fontMetrics = QApplication::fontMetrics();
  option.palette = QApplication::palette();
  option.reservedShortcutWidth = 120;
  QImage image(option.rect.size(), QImage::Format_ARGB32);
  image.fill(Qt::white);
  QPainter painter(&image);
  painter.setLayoutDirection(Qt::RightToLeft);  // as QMenu's painter in a right-to-left window
  style.drawControl(QStyle::CE_MenuItem, &option, &painter);
  return image;
}

TEST(MenuShortcutStyle, RightToLeftTheKeysReadAsThePlatformWritesThem) {
  const MenuShortcutStyle style;
  const std::unique_ptr<QStyle> base(QStyleFactory::create(QApplication::style()->name()));
  const QString item = QStringLiteral("تكبير\tCtrl++");
  const QString isolated = QStringLiteral("تكبير\t\u2066Ctrl++\u2069");
  const QImage drawn = drawItem(style, item);
  EXPECT_EQ(drawn, drawItem(*base, isolated));
  EXPECT_NE(drawItem(*base, item), drawItem(*base, isolated)) << "the base style reorders nothing";
}

}  // namespace
}  // namespace bd
