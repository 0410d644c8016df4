// SPDX-License-Identifier: MIT
// Runs the built `bulldozer` as a user would, for the command-line tests: one way to start it,
// feed its standard input, and collect its exit code, standard output and standard error.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <QByteArray>
#include <QProcess>
#include <QProcessEnvironment>
#include <QString>
#include <QStringList>
#include <QTemporaryDir>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tests/support/build_tree_qt.h"

namespace bd::test {

struct CliRun {
  int exitCode = -1;  // -1: crashed or timed out
  std::string out, err;
};

// `program arguments...` fed `input`, with `env` added to this process's environment.
inline CliRun runProgram(const QString& program, const QStringList& arguments,
                         const std::string& input, int timeoutMs,
                         const std::vector<std::pair<QString, QString>>& env = {}) {
  QProcess p;
  if (!env.empty()) {
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    for (const auto& [name, value] : env)
      environment.insert(name, value);
    p.setProcessEnvironment(environment);
  }
  p.start(program, arguments);
  if (!p.waitForStarted(timeoutMs))
    return {-1, {}, "could not start " + program.toStdString()};
  if (!input.empty())
    p.write(input.data(), static_cast<qint64>(input.size()));
  p.closeWriteChannel();
  CliRun run;
  if (!p.waitForFinished(timeoutMs)) {
    p.kill();
    p.waitForFinished();
    run.err = "timed out after " + std::to_string(timeoutMs) + " ms\n";
  } else if (p.exitStatus() == QProcess::NormalExit) {
    run.exitCode = p.exitCode();
  }
  run.out = p.readAllStandardOutput().toStdString();
  run.err += p.readAllStandardError().toStdString();
  return run;
}

// bulldozer-studio offscreen with `dir` for its settings and data (never the user's), as the
// studio's command-line tests run it (two minutes at most).
inline CliRun runStudio(const QTemporaryDir& dir, const QStringList& arguments) {
  return runProgram(qPath(studioProgram()), arguments, {}, 120000,
                    {{"QT_QPA_PLATFORM", "offscreen"},
                     {"XDG_CONFIG_HOME", dir.filePath("config")},
                     {"XDG_DATA_HOME", dir.filePath("data")},
                     {"XDG_RUNTIME_DIR", dir.path()}});
}

// `bulldozer ARGUMENTS...`, without a shell.
inline CliRun runBulldozer(const QStringList& arguments, const std::string& input = {},
                           int timeoutMs = 300000) {
  return runProgram(test::qPath(test::cliProgram()), arguments, input, timeoutMs);
}

// `bulldozer` and an argument line as a shell reads it (paths quoted with '...').
inline CliRun runBulldozerLine(const std::string& line, const std::string& input = {},
                               int timeoutMs = 300000) {
  const QString command =
      "'" + test::qPath(test::cliProgram()) + "' " + QString::fromStdString(line);
  return runProgram(QStringLiteral("/bin/sh"), {QStringLiteral("-c"), command}, input, timeoutMs);
}

inline std::string readText(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}
inline bool startsWith(const std::string& text, const std::string& prefix) {
  return text.rfind(prefix, 0) == 0;
}
inline std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos)
    return {};
  return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
}
inline int lineCount(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

// A fresh, empty directory for the running test: <tmp>/<prefix>_<pid>_<test name>.
inline std::filesystem::path scratchDir(const std::string& prefix) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      (prefix + "_" + std::to_string(::getpid()) + "_" + (info ? info->name() : "none"));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace bd::test
