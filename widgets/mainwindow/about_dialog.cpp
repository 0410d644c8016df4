// SPDX-License-Identifier: MIT
#include "widgets/mainwindow/about_dialog.h"

#include <QDialogButtonBox>
#include <QEvent>
#include <QLabel>
#include <QTextBrowser>
#include <QVBoxLayout>

#include "bulldozer/version.h"

namespace bd {

namespace {

// A linked library: its name, what it does here and its licence as Debian 12 ships it
// (/usr/share/doc/<package>/copyright).
struct Library {
  const char* name;
  const char* version;
  const char* licence;
  const char* url;
};

// The versions are the ones the build found (Debian 12); the licences those packages declare.
constexpr Library kLibraries[] = {
    {"Qt", "6.4", "LGPL-3.0-only or GPL-2.0-or-later", "https://www.qt.io/licensing/"},
    {"Qt Data Visualization", "6.4", "GPL-3.0-only",
     "https://doc.qt.io/qt-6/qtdatavis3d-index.html"},
    {"Eigen", "3.4", "MPL-2.0", "https://eigen.tuxfamily.org"},
    {"OpenCV", "4.6", "Apache-2.0", "https://opencv.org/license/"},
    {"QCustomPlot", "2.1", "GPL-3.0-or-later", "https://www.qcustomplot.com"},
    {"OMPL", "1.5", "BSD-3-Clause", "https://ompl.kavrakilab.org/license.html"},
    {"yaml-cpp", "0.7", "MIT", "https://github.com/jbeder/yaml-cpp"},
    {"nlohmann-json", "3.11", "MIT", "https://github.com/nlohmann/json"},
};

}  // namespace

AboutDialog::AboutDialog(QWidget* parent) : QDialog(parent) {
  setObjectName(QStringLiteral("aboutDialog"));
  auto* layout = new QVBoxLayout(this);
  m_heading = new QLabel(this);
  m_heading->setObjectName(QStringLiteral("aboutHeading"));
  m_heading->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(m_heading);
  m_body = new QTextBrowser(this);
  m_body->setObjectName(QStringLiteral("aboutBody"));
  m_body->setOpenExternalLinks(true);
  layout->addWidget(m_body, 1);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
  resize(640, 560);
  retranslateUi();
}

QString AboutDialog::heading() const {
  return m_heading->text();
}

QString AboutDialog::body() const {
  return m_html;
}

QString AboutDialog::paperCitation() {
  return QStringLiteral(
      "M. Baziyad, M. Al Shohna, T. Rabie: \"The Bulldozer Technique: Efficient Elimination of "
      "Local Minima Traps for APF-Based Robot Navigation\", University of Sharjah");
}

QString AboutDialog::paperUrl() {
  // The paper's source names no DOI yet: the link finds it by its title.
  return QStringLiteral(
      "https://scholar.google.com/scholar?q=%22The+Bulldozer+Technique%3A+Efficient+Elimination+"
      "of+Local+Minima+Traps+for+APF-Based+Robot+Navigation%22");
}

void AboutDialog::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange)
    retranslateUi();
  QDialog::changeEvent(event);
}

void AboutDialog::retranslateUi() {
  setWindowTitle(tr("About Bulldozer Studio"));
  m_heading->setText(QStringLiteral("<h2>Bulldozer Studio %1</h2>")
                         .arg(QString::fromLatin1(kVersionString).toHtmlEscaped()));
  QString html;
  html +=
      QStringLiteral("<p>%1</p>")
          .arg(tr(
              "Draw and edit maps, place start and goal, plan paths for a mobile robot with the "
              "Bulldozer technique, compare it with the baselines, follow the path with a tracking "
              "controller and send it to a robot."));
  html += QStringLiteral("<p>%1<br><a href=\"%2\">%3</a></p>")
              .arg(tr("The paper it implements:"), paperUrl(), paperCitation().toHtmlEscaped());
  html += QStringLiteral("<h3>%1</h3><p>%2</p>")
              .arg(tr("Licence"),
                   tr("Bulldozer Studio's own source code is under the MIT licence. The "
                      "application as built links QCustomPlot and Qt Data Visualization, which "
                      "are under the GPL version 3, so the application as a whole is distributed "
                      "under the terms of the GPL version 3 or later."));
  html += QStringLiteral("<h3>%1</h3><table cellpadding=\"3\">").arg(tr("Libraries"));
  html += QStringLiteral(
              "<tr><th align=\"left\">%1</th><th align=\"left\">%2</th>"
              "<th align=\"left\">%3</th></tr>")
              .arg(tr("Library"), tr("Version"), tr("Licence"));
  for (const Library& lib : kLibraries)
    html += QStringLiteral("<tr><td><a href=\"%1\">%2</a></td><td>%3</td><td>%4</td></tr>")
                .arg(QString::fromLatin1(lib.url), QString::fromLatin1(lib.name),
                     QString::fromLatin1(lib.version), QString::fromLatin1(lib.licence));
  html += QStringLiteral("</table><p>%1</p>")
              .arg(tr("Qt version at run time: %1").arg(QString::fromLatin1(qVersion())));
  m_html = html;
  m_body->setHtml(html);
}

}  // namespace bd
