// SPDX-License-Identifier: MIT
// For the packaging tests: run a program with a few environment variables set, find the
// packaging tools, and install the build tree into a prefix the way a user would
// (`cmake --install BUILD --prefix PREFIX`).
#pragma once

#include <QProcess>
#include <QProcessEnvironment>
#include <QStandardPaths>
#include <QString>
#include <QStringList>
#include <filesystem>
#include <system_error>
#include <utility>
#include <vector>

#include "tests/support/build_tree_qt.h"
#include "tests/support/cli_runner.h"

namespace bd::test {

// The desktop entry's and the metainfo's name (resources/).
inline const QString kAppId = QStringLiteral("io.github.bulldozerstudio.BulldozerStudio");

// `program arguments...` with `env` added to this process's environment.
inline CliRun runWithEnv(const QString& program, const QStringList& arguments,
                         const std::vector<std::pair<QString, QString>>& env = {},
                         int timeoutMs = 300000) {
  return runProgram(program, arguments, {}, timeoutMs, env);
}

// The names of the tools in `tools` that are not on PATH, space separated (empty: all there).
inline std::string missingTools(const QStringList& tools) {
  QStringList missing;
  for (const QString& tool : tools)
    if (QStandardPaths::findExecutable(tool).isEmpty())
      missing << tool;
  return missing.join(QLatin1Char(' ')).toStdString();
}

// scratchDir(prefix), removed again when the test ends (installs and packages are megabytes).
class ScopedScratchDir {
 public:
  explicit ScopedScratchDir(const std::string& prefix) : m_path(scratchDir(prefix)) {}
  ~ScopedScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(m_path, ignored);
  }
  ScopedScratchDir(const ScopedScratchDir&) = delete;
  ScopedScratchDir& operator=(const ScopedScratchDir&) = delete;
  const std::filesystem::path& path() const { return m_path; }
  QString qpath() const { return QString::fromStdString(m_path.string()); }

 private:
  std::filesystem::path m_path;
};

// `cmake --install <this build tree> --prefix prefix`.
inline CliRun installBuildTree(const QString& prefix) {
  return runWithEnv(test::qPath(test::cmakeProgram()),
                    {QStringLiteral("--install"), test::qPath(test::binaryDir()),
                     QStringLiteral("--prefix"), prefix});
}

}  // namespace bd::test
