// SPDX-License-Identifier: MIT
// Numbers inside sentences (step texts, explanations, undo texts): in the language's digits and
// decimal sign (Arabic-Indic digits in Arabic, "40,6" in German), without group separators
// ("block 1234", "1000.0", as the views label them). Figures keep their own labels.
#pragma once

#include <QLocale>
#include <QString>

namespace bd {

inline QLocale textLocale() {
  QLocale locale;
  locale.setNumberOptions(locale.numberOptions() | QLocale::OmitGroupSeparator);
  return locale;
}

// A count or an id.
inline QString textNumber(qlonglong n) {
  return textLocale().toString(n);
}

// A value with `decimals` decimals.
inline QString textValue(double v, int decimals = 1) {
  return textLocale().toString(v, 'f', decimals);
}

}  // namespace bd
