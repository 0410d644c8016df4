// SPDX-License-Identifier: MIT
// Help > About: the version (bulldozer/version.h: CMake's project version and the git revision),
// what the product does, the paper it implements (a link) and the licences of the product and of
// every library it links.
#pragma once

#include <QDialog>

class QLabel;
class QTextBrowser;

namespace bd {

class AboutDialog : public QDialog {
  Q_OBJECT

 public:
  explicit AboutDialog(QWidget* parent = nullptr);

  // The dialog's texts: the heading (name and version) and the body (HTML).
  QString heading() const;
  QString body() const;

  // The paper's citation as About shows it (from its LaTeX source: authors, title) and the link.
  static QString paperCitation();
  static QString paperUrl();

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslateUi();

  QLabel* m_heading;
  QTextBrowser* m_body;
  QString m_html;  // the body as set (QTextBrowser::toHtml rewrites it)
};

}  // namespace bd
