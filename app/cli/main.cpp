// SPDX-License-Identifier: MIT
// `bulldozer`: the command line of Bulldozer Studio.
#include <QCoreApplication>
#include <cstdio>
#include <exception>

#include "app/cli/commands.h"
#include "bulldozer/version.h"
#include "planner/core/input_error.h"

namespace {

void printUsage(std::FILE* out) {
  std::fprintf(out, "Usage: bulldozer <command> [options]\n\nCommands:\n");
  for (const auto& c : bd::cli::commands())
    std::fprintf(out, "  %-10s %s\n", c.name, c.summary);
  std::fprintf(out,
               "\nRun 'bulldozer <command> --help' for a command's options,\n"
               "'bulldozer --version' for the version.\n");
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  QCoreApplication::setApplicationName("bulldozer");
  QStringList args = QCoreApplication::arguments();
  if (args.size() < 2) {
    printUsage(stderr);
    return bd::cli::kInvalidInput;
  }
  const QString name = args.at(1);
  if (name == "--help" || name == "-h" || name == "help") {
    printUsage(stdout);
    return bd::cli::kOk;
  }
  if (name == "--version" || name == "-v" || name == "version") {
    std::printf("bulldozer %s\n", bd::kVersionString);
    return bd::cli::kOk;
  }
  for (const auto& c : bd::cli::commands()) {
    if (name != c.name)
      continue;
    QStringList rest = args.mid(2);
    rest.prepend(QString("bulldozer ") + c.name);
    try {
      return c.run(rest);
    } catch (const bd::InputError& e) {
      std::fprintf(stderr, "bulldozer %s: %s\n", c.name, e.what());
      return bd::cli::kInvalidInput;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bulldozer %s: internal error: %s\n", c.name, e.what());
      return bd::cli::kPlannerFailed;
    }
  }
  std::fprintf(stderr, "bulldozer: unknown command '%s' (see 'bulldozer --help')\n",
               qPrintable(name));
  return bd::cli::kInvalidInput;
}
