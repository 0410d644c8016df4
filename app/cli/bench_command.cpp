// SPDX-License-Identifier: MIT
#include "app/cli/bench_command.h"

#include <QCommandLineParser>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <string>
#include <thread>

#include "app/cli/bench_arguments.h"
#include "app/cli/bench_modes.h"
#include "app/cli/bench_table.h"
#include "app/cli/cli_common.h"
#include "app/cli/commands.h"
#include "planner/core/input_error.h"

namespace bd::cli {

namespace {

std::string machineDescription() {
  std::string model = "unknown CPU";
  std::ifstream cpu("/proc/cpuinfo");
  for (std::string line; std::getline(cpu, line);)
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  char date[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  return std::to_string(std::thread::hardware_concurrency()) + " cores (nproc), " + model + ", " +
         date + ", one process, single-threaded planners";
}

}  // namespace

int runBench(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Reproduces the paper's comparisons and benchmarks the planners.\n"
      "  paper               maps/map1..4: Bulldozer, A*, PRM, RRT, RRT-Connect, RRT*, APFs, "
      "fluid\n"
      "  optimizers          GWO, PSO, GA, ABC and exact at population 10..100\n"
      "  movingai FILE.scen  every listed planner on a stratified sample of the queries\n"
      "  scaling             map sizes 100..8000 px and maps/warehouse.yaml, time per phase\n"
      "Markdown on stdout; exit 0 when the benchmark ran (failures of planners are rows), 1 for "
      "bad input.");
  parser.addHelpOption();
  parser.addPositionalArgument("mode", "paper | optimizers | movingai | scaling");
  parser.addPositionalArgument("file", "movingai: the .scen file", "[FILE.scen]");
  const BenchOptions options;
  options.addTo(parser);
  if (!parser.parse(arguments))
    throw InputError(parser.errorText().toStdString());
  if (parser.isSet("help")) {
    printCommandHelp(parser,
                     "bulldozer bench paper|optimizers|movingai FILE.scen|scaling [options]");
    return kOk;
  }
  const QStringList positional = parser.positionalArguments();
  if (positional.isEmpty())
    throw InputError("which benchmark? paper, optimizers, movingai FILE.scen or scaling");
  const BenchArguments a = readBenchArguments(parser, options);
  const BenchSettings& settings = a.settings;

  const QString mode = positional.front();
  BenchReport report;
  if (mode == "paper") {
    report = runPaperBench(a);
  } else if (mode == "optimizers") {
    report = runOptimizersBench(a);
  } else if (mode == "movingai") {
    report = runMovingAiBench(a);
  } else if (mode == "scaling") {
    report = runScalingBench(a);
  } else {
    throw InputError("unknown benchmark '" + mode.toStdString() +
                     "' (paper, optimizers, movingai or scaling)");
  }
  report.machine = machineDescription();
  report.settings = "--runs " + std::to_string(settings.runs) + " --seed " +
                    std::to_string(settings.seed) + " --timeout " +
                    fixed(settings.timeoutSeconds, 1) + " s";
  std::fputs(toMarkdown(report).c_str(), stdout);
  if (parser.isSet(options.csv))
    writeTextFileAtomically(parser.value(options.csv).toStdString(), toCsv(report));
  if (parser.isSet(options.json))
    writeTextFileAtomically(parser.value(options.json).toStdString(), toJson(report));
  return kOk;
}

}  // namespace bd::cli
