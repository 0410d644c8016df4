// SPDX-License-Identifier: MIT
// The application's translations (translations/*.ts, compiled into the widgets library's
// resources under :/i18n). English is the source language and needs none.
#pragma once

#include <QLocale>

class QCoreApplication;

namespace bd {

// Installs the translation that best matches `locale` (e.g. German for de_DE); false when there
// is none (English, or a language not translated yet). Replaces an earlier installed one.
bool installTranslation(QCoreApplication& app, const QLocale& locale);

}  // namespace bd
