// SPDX-License-Identifier: MIT
// The application's languages: its own translations (translations/*.ts, compiled into the widgets
// library's resources under :/i18n) and Qt's (qtbase_*.qm from QLibraryInfo's translations path,
// Debian's qt6-translations-l10n), switched at run time. English is the source language.
#pragma once

#include <QLocale>
#include <QString>
#include <QStringList>

class QCoreApplication;

namespace bd {

// Installs the translation that best matches `locale` (e.g. German for de_DE) and Qt's own;
// false when there is none (English, or a language not translated yet). Replaces the ones
// installed before. Sets neither the layout direction nor the number locale: setLanguage does.
bool installTranslation(QCoreApplication& app, const QLocale& locale);

// The languages the Language menu offers, as codes: "en", "de", "ar".
QStringList offeredLanguages();
// A language's name in that language ("Deutsch", "العربية"), as the Language menu shows it.
QString nativeLanguageName(const QString& code);
// The offered language `code` stands for: "de" for "de" or "de_AT"; "" (or "system") means the
// system's language; a language not offered is English.
QString resolveLanguage(const QString& code);

// Switches the whole application to `code` ("" = the system's language): the translations, the
// default QLocale (numbers shown to a person), the layout direction (Arabic right to left) and the
// locale of every open window. Every widget receives QEvent::LanguageChange and retranslates.
// Returns the language applied ("en", "de" or "ar").
QString setLanguage(const QString& code);
// The choice last made in the Language menu ("" = the system's), as setLanguage got it.
QString chosenLanguage();

// The choice persisted in QSettings ("ui/language"; "" = the system's).
QString storedLanguage();
void storeLanguage(const QString& code);

}  // namespace bd
