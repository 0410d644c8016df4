// SPDX-License-Identifier: MIT
#include "widgets/mainwindow/translation.h"

#include <QApplication>
#include <QLibraryInfo>
#include <QRegularExpression>
#include <QSettings>
#include <QTranslator>
#include <QWidget>
#include <memory>


namespace bd {

namespace {

// A translation as the application reads it.
// - Arabic is written joined: an underlined mnemonic letter ("&") breaks the joining of the
//   letters around it, so Arabic menus and buttons have none: the '&' marks are dropped from every
//   text (the application's and Qt's own: "&OK").
class Translator : public QTranslator {
 public:
  explicit Translator(bool mnemonics) : m_mnemonics(mnemonics) {}

  QString translate(const char* context, const char* sourceText, const char* disambiguation,
                    int n) const override {
    QString text = QTranslator::translate(context, sourceText, disambiguation, n);
    // A lone '&' marks the mnemonic; "&&", a literal '&', stays as the widget expects it.
    if (!m_mnemonics && text.contains(QLatin1Char('&')))
      text.remove(QRegularExpression(QStringLiteral("&(?!&)(?<!&&)")));
    return text;
  }

 private:
  bool m_mnemonics;
};

bool hasMnemonics(const QString& language) {
  return language != QLatin1String("ar");
}

// The translators installed now (the application's and Qt's); replaced as a pair.
struct Installed {
  std::unique_ptr<QTranslator> own;
  std::unique_ptr<QTranslator> qt;
};

Installed& installed() {
  static Installed translators;
  return translators;
}

QString& chosen() {
  static QString code;
  return code;
}

QLocale localeOf(const QString& code) {
  return code.isEmpty() || code == QLatin1String("system") ? QLocale::system() : QLocale(code);
}

void removeInstalled(QCoreApplication& app) {
  Installed& now = installed();
  for (auto* t : {&now.own, &now.qt})
    if (*t) {
      app.removeTranslator(t->get());
      t->reset();
    }
}

}  // namespace

bool installTranslation(QCoreApplication& app, const QLocale& locale) {
  removeInstalled(app);
  const QString language = resolveLanguage(locale.name());
  if (language == QLatin1String("en"))
    return false;
  auto own = std::make_unique<Translator>(hasMnemonics(language));
  if (!own->load(QStringLiteral(":/i18n/bulldozer-studio_") + language))
    return false;
  // Qt's own strings (the buttons of standard dialogs, "Ctrl" in shortcuts): missing is no error,
  // the application's translation still applies.
  auto qt = std::make_unique<Translator>(hasMnemonics(language));
  if (qt->load(QStringLiteral("qtbase_") + language,
               QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
    app.installTranslator(qt.get());
    installed().qt = std::move(qt);
  }
  app.installTranslator(own.get());
  installed().own = std::move(own);
  return true;
}

QStringList offeredLanguages() {
  return {QStringLiteral("en"), QStringLiteral("de"), QStringLiteral("ar")};
}

QString nativeLanguageName(const QString& code) {
  if (code == QLatin1String("de"))
    return QStringLiteral("Deutsch");
  if (code == QLatin1String("ar"))
    return QStringLiteral("العربية");
  return QStringLiteral("English");
}

QString resolveLanguage(const QString& code) {
  const QLocale locale = localeOf(code);
  switch (locale.language()) {
    case QLocale::German:
      return QStringLiteral("de");
    case QLocale::Arabic:
      return QStringLiteral("ar");
    default:
      return QStringLiteral("en");
  }
}

QString setLanguage(const QString& code) {
  chosen() = code == QLatin1String("system") ? QString() : code;
  const QString language = resolveLanguage(code);
  // Numbers follow the chosen language; the system's choice keeps the system's own formats when
  // its language is the one applied (de_AT stays de_AT), otherwise the language's defaults.
  const QLocale system = QLocale::system();
  const bool keepSystem = chosen().isEmpty() && resolveLanguage(system.name()) == language;
  const QLocale locale = keepSystem ? system
                         : language == QLatin1String("en")
                             ? QLocale(QLocale::English, QLocale::UnitedStates)
                             : QLocale(language);
  QLocale::setDefault(locale);
  if (QCoreApplication* app = QCoreApplication::instance()) {
    installTranslation(*app, locale);
    if (qobject_cast<QGuiApplication*>(app))
      QGuiApplication::setLayoutDirection(locale.textDirection());
    if (qobject_cast<QApplication*>(app))
      for (QWidget* window : QApplication::topLevelWidgets())
        window->setLocale(locale);
  }
  return language;
}

QString chosenLanguage() {
  return chosen();
}

QString storedLanguage() {
  return QSettings().value(QStringLiteral("ui/language")).toString();
}

void storeLanguage(const QString& code) {
  QSettings().setValue(QStringLiteral("ui/language"), code);
}

}  // namespace bd
