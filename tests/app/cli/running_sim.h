// SPDX-License-Identifier: MIT
// The robot simulator `bulldozer-robot-sim` as a child process, for the tests that run the command
// line or the application against it, and a free UDP or TCP port for a link on 127.0.0.1.
#pragma once

#include <QProcess>
#include <QStringList>
#include <string>

#include "tests/support/build_tree_qt.h"
#include "tests/support/cli_runner.h"
#include "tests/support/free_port.h"

namespace bd::test {

// The simulator as a child process; its first output line names its device (--pty) or link.
class RunningSim {
 public:
  bool start(const QStringList& arguments) {
#ifdef BULLDOZER_HAS_ROBOT_SIM
    m_process.start(test::qPath(test::robotSimProgram()), arguments + QStringList{"--quiet"});
    if (!m_process.waitForStarted(10000))
      return false;
    while (!m_process.canReadLine()) {
      if (!m_process.waitForReadyRead(10000))
        return false;
    }
    m_firstLine = trimmed(m_process.readLine().toStdString());
    return true;
#else
    (void)arguments;
    return false;
#endif
  }
  ~RunningSim() {
    if (m_process.state() == QProcess::NotRunning)
      return;
    m_process.terminate();
    if (!m_process.waitForFinished(5000)) {
      m_process.kill();
      m_process.waitForFinished(5000);
    }
  }
  const std::string& firstLine() const {
    return m_firstLine;
  }
  std::string errors() {
    return m_process.readAllStandardError().toStdString();
  }

 private:
  QProcess m_process;
  std::string m_firstLine;
};

}  // namespace bd::test
