// SPDX-License-Identifier: MIT
#include "widgets/mainwindow/menu_shortcut_style.h"

#include <QApplication>
#include <QStyleFactory>
#include <QStyleOptionMenuItem>

namespace bd {

MenuShortcutStyle::MenuShortcutStyle()
    : QProxyStyle(QStyleFactory::create(QApplication::style()->name())) {}

void MenuShortcutStyle::drawControl(ControlElement element, const QStyleOption* option,
                                    QPainter* painter, const QWidget* widget) const {
  const auto* item = qstyleoption_cast<const QStyleOptionMenuItem*>(option);
  const qsizetype tab = item ? item->text.indexOf(QLatin1Char('\t')) : -1;
  if (element != CE_MenuItem || option->direction != Qt::RightToLeft || tab < 0) {
    QProxyStyle::drawControl(element, option, painter, widget);
    return;
  }
  QStyleOptionMenuItem isolated(*item);
  isolated.text =
      item->text.left(tab + 1) + QChar(0x2066) + item->text.mid(tab + 1) + QChar(0x2069);
  QProxyStyle::drawControl(element, &isolated, painter, widget);
}

}  // namespace bd
