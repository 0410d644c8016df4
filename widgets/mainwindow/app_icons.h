// SPDX-License-Identifier: MIT
// The application's icons, embedded under :/icons: the window icon (resources/icons/hicolor) and
// the tool and toolbar icons (resources/icons/tools/<name>.svg).
#pragma once

#include <QIcon>
#include <QString>

class QWidget;

namespace bd {

// The application icon in every size shipped (16 to 256 pixels).
QIcon applicationIcon();

// resources/icons/tools/<name>.svg, or a null icon when there is none.
QIcon toolIcon(const QString& name);

// Gives every action below `root` whose object name has an icon its icon: the tools
// ("tool_<id>" -> <id>.svg) and the toolbar's undo, redo, plan, cancel, live, pixelGrid and
// blockGrid. Returns how many actions got one.
int applyActionIcons(QWidget* root);

}  // namespace bd
