// SPDX-License-Identifier: MIT
// The four benchmarks of `bulldozer bench`, one file each (bench_paper.cpp, bench_optimizers.cpp,
// bench_movingai.cpp, bench_scaling.cpp): each reads the options that are its own from the
// arguments the shared prologue parsed (bench_arguments.h) and returns its tables.
#pragma once

#include "app/cli/bench_arguments.h"
#include "app/cli/bench_table.h"

namespace bd::cli {

// paper: maps/map1..4, Bulldozer against A*, PRM, RRT, RRT-Connect, RRT*, the APFs and the fluid.
BenchReport runPaperBench(const BenchArguments& arguments);
// optimizers: GWO, PSO, GA, ABC and exact at population 10..100 on --map.
BenchReport runOptimizersBench(const BenchArguments& arguments);
// movingai FILE.scen: every listed planner on a stratified sample of the queries.
BenchReport runMovingAiBench(const BenchArguments& arguments);
// scaling: --map resized to --sizes and maps/warehouse.yaml, time per phase.
BenchReport runScalingBench(const BenchArguments& arguments);

}  // namespace bd::cli
