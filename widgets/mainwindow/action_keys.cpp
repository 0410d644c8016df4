// SPDX-License-Identifier: MIT
#include "widgets/mainwindow/action_keys.h"

#include <QChar>
#include <QGuiApplication>

namespace bd {

QList<QKeySequence> redoKeys() {
  QList<QKeySequence> keys = QKeySequence::keyBindings(QKeySequence::Redo);
  const QKeySequence ctrlY(Qt::CTRL | Qt::Key_Y);
  if (!keys.contains(ctrlY))
    keys << ctrlY;
  return keys;
}

QString keyText(const QKeySequence& key) {
  const QString text = key.toString(QKeySequence::NativeText);
  if (text.isEmpty() || QGuiApplication::layoutDirection() != Qt::RightToLeft)
    return text;
  return QChar(0x2066) + text + QChar(0x2069);
}

QString withKeys(const QString& text, const QKeySequence& key) {
  return key.isEmpty() ? text : QStringLiteral("%1 (%2)").arg(text, keyText(key));
}

QString stripMnemonic(QString text) {
  QString out;
  out.reserve(text.size());
  for (qsizetype i = 0; i < text.size(); ++i) {
    if (text[i] == QLatin1Char('&')) {
      if (i + 1 < text.size() && text[i + 1] == QLatin1Char('&'))
        out += text[++i];  // "&&" is a literal '&'
      continue;
    }
    out += text[i];
  }
  return out;
}

}  // namespace bd
