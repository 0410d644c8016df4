// SPDX-License-Identifier: MIT
#include "app/cli/key_command.h"

#include <QCommandLineParser>
#include <cstdio>

#include "app/cli/cli_common.h"
#include "app/cli/commands.h"
#include "app/cli/send_command.h"
#include "planner/core/input_error.h"
#include "planner/link/signing.h"

namespace bd::cli {

int runKey(const QStringList& arguments) {
  QCommandLineParser args;
  args.setApplicationDescription(
      "Makes a MAVLink 2 signing key: 32 random bytes (OpenSSL), written as 64 hex digits to "
      "FILE with mode 0600. An existing FILE is never replaced. Give the same file to both ends "
      "of the link: bulldozer send --signing-key FILE, bulldozer-robot-sim --signing-key FILE. "
      "The key is not printed.");
  args.addHelpOption();
  args.addPositionalArgument("new", "Make a new key.");
  args.addPositionalArgument("FILE", "Where to write it (must not exist).");
  if (arguments.size() > 1 && arguments.at(1) == QLatin1String("provision"))
    return runKeyProvision(arguments);
  if (!args.parse(arguments))
    throw InputError(args.errorText().toStdString());
  if (args.isSet("help")) {
    printCommandHelp(args, "bulldozer key new FILE | bulldozer key provision ... (--help)");
    return kOk;
  }
  const QStringList positional = args.positionalArguments();
  if (positional.isEmpty() || positional.first() != QLatin1String("new"))
    throw InputError("expected 'new FILE' (bulldozer key new FILE)");
  if (positional.size() != 2)
    throw InputError("bulldozer key new takes one FILE");
  const QString file = positional.at(1);
  mav::writeNewKeyFile(file.toStdString());  // InputError names the file
  std::printf("wrote a new signing key to %s (mode 0600)\n", qPrintable(file));
  return kOk;
}

}  // namespace bd::cli
