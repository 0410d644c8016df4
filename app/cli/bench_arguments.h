// SPDX-License-Identifier: MIT
// The shared prologue of `bulldozer bench`: its options, declared once, and the settings every
// benchmark reads (--runs, --seed, --timeout, --maps, --map); each benchmark reads its own options
// (--sample, --planners, --sizes) itself (bench_modes.h).
#pragma once

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QString>
#include <QStringList>

#include "app/cli/bench_runner.h"

namespace bd::cli {

// Every option of `bulldozer bench`, in the order its --help lists them.
struct BenchOptions {
  QCommandLineOption runs{"runs", "warm runs per measurement (default 5)", "N", "5"};
  QCommandLineOption seed{"seed", "first seed of the seeded planners (default 1)", "S", "1"};
  QCommandLineOption timeout{"timeout", "seconds per plan before Timeout (default 10)", "SEC",
                             "10"};
  QCommandLineOption csv{"csv", "also write the tables as CSV", "F"};
  QCommandLineOption json{"json", "also write the tables as JSON", "F"};
  QCommandLineOption sample{"sample", "movingai: queries to sample, by bucket (0 = all)", "K",
                            "50"};
  QCommandLineOption maps{"maps", "paper: the folder with map1..4.yaml (default maps)", "DIR",
                          "maps"};
  QCommandLineOption map{"map", "optimizers, scaling: the map (default DIR/map4.yaml)", "FILE"};
  QCommandLineOption planners{
      "planners",
      "movingai, scaling: comma-separated planners (default all registered; scaling: "
      "bulldozer,astar,rrt-connect)",
      "LIST"};
  QCommandLineOption sizes{
      "sizes", "scaling: comma-separated map sizes in px (default 100,250,500,1000,2000,4000,8000)",
      "LIST"};

  void addTo(QCommandLineParser& parser) const;
};

// The parsed command line and what every benchmark reads from it.
struct BenchArguments {
  const QCommandLineParser& parser;
  const BenchOptions& options;
  QStringList positional;  // the mode, then movingai's FILE.scen
  BenchSettings settings;  // --runs, --seed, --timeout
  QString mapsDir;         // --maps
  QString mapFile;         // --map, or map4.yaml in mapsDir

  // The option's value as a whole number in lo..hi (InputError naming the option otherwise).
  long long integer(const QCommandLineOption& option, long long lo, long long hi) const;
};

// Reads the settings every benchmark shares from `parser` (InputError for a bad value).
BenchArguments readBenchArguments(const QCommandLineParser& parser, const BenchOptions& options);

}  // namespace bd::cli
