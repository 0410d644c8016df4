// SPDX-License-Identifier: MIT
// The window's menus in a right-to-left language: each item's shortcut drawn as the platform
// writes it, left to right ("Ctrl++", not "++Ctrl"). QMenu draws "text\tkeys" in the item's
// direction, and the bidirectional algorithm moves the '+' signs of a key to its other end; the
// keys are isolated left to right (U+2066 ... U+2069) before the base style draws the item.
#pragma once

#include <QProxyStyle>

namespace bd {

class MenuShortcutStyle : public QProxyStyle {
  Q_OBJECT

 public:
  MenuShortcutStyle();  // over a new instance of the application's style

  void drawControl(ControlElement element, const QStyleOption* option, QPainter* painter,
                   const QWidget* widget = nullptr) const override;
};

}  // namespace bd
