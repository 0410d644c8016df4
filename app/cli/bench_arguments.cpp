// SPDX-License-Identifier: MIT
#include "app/cli/bench_arguments.h"

#include <QDir>
#include <string>

#include "planner/core/input_error.h"

namespace bd::cli {

void BenchOptions::addTo(QCommandLineParser& parser) const {
  parser.addOptions({runs, seed, timeout, csv, json, sample, maps, map, planners, sizes});
}

long long BenchArguments::integer(const QCommandLineOption& o, long long lo, long long hi) const {
  bool ok = false;
  const long long v = parser.value(o).toLongLong(&ok);
  if (!ok || v < lo || v > hi)
    throw InputError("--" + o.names().front().toStdString() + ": '" +
                     parser.value(o).toStdString() + "' is not a whole number in " +
                     std::to_string(lo) + ".." + std::to_string(hi));
  return v;
}

BenchArguments readBenchArguments(const QCommandLineParser& parser, const BenchOptions& o) {
  BenchArguments a{parser, o, parser.positionalArguments(), {}, {}, {}};
  a.settings.runs = static_cast<int>(a.integer(o.runs, 1, 100000));
  a.settings.seed = a.integer(o.seed, 0, 2000000000);
  bool ok = false;
  a.settings.timeoutSeconds = parser.value(o.timeout).toDouble(&ok);
  if (!ok || !(a.settings.timeoutSeconds > 0))
    throw InputError("--timeout: '" + parser.value(o.timeout).toStdString() +
                     "' is not a positive number of seconds");
  a.mapsDir = parser.value(o.maps);
  a.mapFile = parser.isSet(o.map) ? parser.value(o.map) : QDir(a.mapsDir).filePath("map4.yaml");
  return a;
}

}  // namespace bd::cli
