// SPDX-License-Identifier: MIT
// The keys of the window's actions as the platform has them (QKeySequence's standard keys), and
// how a key is written next to a text in every language: "Plan (F5)", the key kept left to right
// inside right-to-left text ("Ctrl++" stays "Ctrl++" in Arabic, not "++Ctrl").
#pragma once

#include <QKeySequence>
#include <QList>
#include <QString>

namespace bd {

// The platform's Redo keys (Ctrl+Shift+Z on GNOME and X11), with Ctrl+Y added where the platform
// lacks it: the key most users try first (Windows, KDE, office and drawing programs).
QList<QKeySequence> redoKeys();

// `key` as the platform writes it; in a right-to-left layout wrapped in a left-to-right isolate
// (U+2066 ... U+2069), so that the text around it cannot reorder its parts. Empty for no key.
QString keyText(const QKeySequence& key);
// "text (key)", or `text` alone without a key.
QString withKeys(const QString& text, const QKeySequence& key);
// A menu text without its mnemonic marks: "&Undo" -> "Undo", "Save && Quit" -> "Save & Quit".
QString stripMnemonic(QString text);

}  // namespace bd
