// SPDX-License-Identifier: MIT
#include "widgets/mainwindow/translation.h"

#include <QCoreApplication>
#include <QTranslator>

namespace bd {

bool installTranslation(QCoreApplication& app, const QLocale& locale) {
  static QTranslator* installed = nullptr;
  if (installed) {
    app.removeTranslator(installed);
    delete installed;
    installed = nullptr;
  }
  auto* translator = new QTranslator(&app);
  if (!translator->load(locale, QStringLiteral("bulldozer-studio"), QStringLiteral("_"),
                        QStringLiteral(":/i18n"))) {
    delete translator;
    return false;
  }
  app.installTranslator(translator);
  installed = translator;
  return true;
}

}  // namespace bd
