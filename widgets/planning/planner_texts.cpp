// SPDX-License-Identifier: MIT
#include "widgets/planning/planner_texts.h"

#include <QCoreApplication>
#include <algorithm>
#include <iterator>

namespace bd {

namespace {

// Every description the planner library gives (Planner::description, ParameterSpec::description),
// word for word, so that lupdate offers them to the translators under the context "PlannerText".
// PlannerTexts.EveryPlannerDescriptionIsListed fails when a planner's text is missing here.
const char* const kPlannerTexts[] = {
    QT_TRANSLATE_NOOP(
        "PlannerText",
        "Potential field in blocks, local minima backfilled with a ramp, block descent with Grey "
        "Wolf Optimization, Dijkstra detours and shortcuts.\nThe Bulldozer technique "
        "(shared/paper/bulldozer-paper.tex)."),
    QT_TRANSLATE_NOOP("PlannerText", "block size s in pixels"),
    QT_TRANSLATE_NOOP(
        "PlannerText",
        "backfill: paper (the paper's ramp, terminating), flood (Priority-Flood with epsilon) or "
        "literal (the published ramp taken literally: stops where it cycles)"),
    QT_TRANSLATE_NOOP(
        "PlannerText",
        "block neighbours: free (joined by free space) or geometric (the paper's 8 neighbours)"),
    QT_TRANSLATE_NOOP("PlannerText", "how the point inside each block is chosen"),
    QT_TRANSLATE_NOOP("PlannerText", "optimizer population (wolves, particles, ...)"),
    QT_TRANSLATE_NOOP("PlannerText", "optimizer iterations per block"),
    QT_TRANSLATE_NOOP("PlannerText", "random seed: same seed, same path"),
    QT_TRANSLATE_NOOP("PlannerText", "robot radius in metres (obstacles inflated)"),
    QT_TRANSLATE_NOOP(
        "PlannerText",
        "metres beyond the robot radius the path keeps from obstacles where the map has room"),
    QT_TRANSLATE_NOOP("PlannerText", "drop waypoints whose neighbours see each other"),
    QT_TRANSLATE_NOOP("PlannerText",
                      "after the shortcuts, pull the path taut around the obstacle corners in its "
                      "own corridor (not in the paper)"),
    QT_TRANSLATE_NOOP("PlannerText",
                      "after the taut path, replace each stretch of six waypoints by the grid's "
                      "shortest path between its ends in its box, pulled taut, when shorter: "
                      "shorter paths in clutter, slower (not in the paper)"),
    QT_TRANSLATE_NOOP("PlannerText",
                      "after the descent, find a near-shortest chain of blocks (weighted A* on the "
                      "block graph); when the descent's chain is more than 3% longer, build the "
                      "path through that one instead, and when it is less than 10% longer, "
                      "through both, keeping the shorter (not in the paper)"),
    QT_TRANSLATE_NOOP("PlannerText",
                      "full (the paper's stages, the corridor check and the taut path) or paper "
                      "(exactly the paper's construction: no corridor check, no taut path, "
                      "whatever --corridor and --taut say)"),
    QT_TRANSLATE_NOOP(
        "PlannerText",
        "if the block descent is stuck, finish with a grid Dijkstra (reported in diagnostics)"),
    QT_TRANSLATE_NOOP(
        "PlannerText",
        "first detour window margin in blocks (it grows until the detour is the shortest)"),
    QT_TRANSLATE_NOOP("PlannerText", "field: a, attraction per pixel"),
    QT_TRANSLATE_NOOP("PlannerText", "field: b, height of one obstacle bump"),
    QT_TRANSLATE_NOOP("PlannerText", "field: Gaussian width sx = sy in pixels"),
    QT_TRANSLATE_NOOP(
        "PlannerText",
        "8-connected A* with the octile heuristic, no corner cutting, on a resampled "
        "grid.\nHart, Nilsson and Raphael 1968; lengths match the Moving AI benchmarks' optima."),
    QT_TRANSLATE_NOOP(
        "PlannerText",
        "cells along the map's longer side (0 = one cell per pixel); a cell is blocked if any "
        "pixel in it is"),
    QT_TRANSLATE_NOOP("PlannerText",
                      "robot radius in metres: obstacles are grown by it before planning"),
    QT_TRANSLATE_NOOP(
        "PlannerText",
        "Harmonic potential (Laplace on free space by SOR) and steepest descent: fluid "
        "flow.\nConnolly, Burns and Weiss 1990; Kim and Khosla 1992."),
    QT_TRANSLATE_NOOP("PlannerText", "most SOR sweeps over the map"),
    QT_TRANSLATE_NOOP("PlannerText",
                      "stop when no pixel changes by more than this, relative to its value"),
    QT_TRANSLATE_NOOP(
        "PlannerText",
        "over-relaxation factor (0 = the optimum for a square, 2 / (1 + sin(pi / n)))"),
    QT_TRANSLATE_NOOP(
        "PlannerText",
        "Standard artificial potential field: gradient descent on the Bulldozer field.\nKhatib "
        "1986; it stops with LocalMinimum where the field traps it."),
    QT_TRANSLATE_NOOP("PlannerText", "length of one descent step in px"),
    QT_TRANSLATE_NOOP("PlannerText", "give up (LocalMinimum) after this many steps"),
    QT_TRANSLATE_NOOP(
        "PlannerText",
        "trap test: steps over which the robot must move a quarter of what it stepped"),
    QT_TRANSLATE_NOOP("PlannerText", "a: attraction per px of distance to the goal"),
    QT_TRANSLATE_NOOP("PlannerText", "b: height of one obstacle cell's Gaussian bump"),
    QT_TRANSLATE_NOOP("PlannerText", "sx = sy: width of the Gaussian bumps in px"),
    QT_TRANSLATE_NOOP(
        "PlannerText",
        "Adaptive-gain APF: descent whose attractive/repulsive gains change at each "
        "trap.\nKhatib 1986 with a gain-adaptation rule (see apf_planners.h); the paper's ref. "
        "[82]."),
    QT_TRANSLATE_NOOP("PlannerText",
                      "percent by which the gains change at each trap (kr up, ka down)"),
    QT_TRANSLATE_NOOP("PlannerText", "traps survived before giving up"),
    QT_TRANSLATE_NOOP(
        "PlannerText",
        "OMPL's probabilistic roadmap, stopped at its first exact solution.\nKavraki, Svestka, "
        "Latombe and Overmars 1996."),
    QT_TRANSLATE_NOOP("PlannerText",
                      "roadmap milestones built before the query (grows on until solved)"),
    QT_TRANSLATE_NOOP(
        "PlannerText",
        "seconds to keep growing the roadmap after the first solution (0 = stop at the first; >0 "
        "is time-dependent)"),
    QT_TRANSLATE_NOOP("PlannerText", "give up (NoPath) after drawing this many random states"),
    QT_TRANSLATE_NOOP("PlannerText", "seed of every random generator"),
    QT_TRANSLATE_NOOP("PlannerText", "shorten the path by straight-line shortcuts"),
    QT_TRANSLATE_NOOP(
        "PlannerText",
        "OMPL's rapidly-exploring random tree, stopped at its first exact solution.\nLaValle "
        "1998."),
    QT_TRANSLATE_NOOP(
        "PlannerText",
        "longest tree edge in px (0 = OMPL's default, a fifth of the map's diagonal)"),
    QT_TRANSLATE_NOOP("PlannerText", "probability of sampling the goal itself"),
    QT_TRANSLATE_NOOP("PlannerText",
                      "OMPL's asymptotically optimal RRT*, returning its best path after N "
                      "iterations.\nKaraman and Frazzoli 2011."),
    QT_TRANSLATE_NOOP("PlannerText", "iterations before the best path is returned"),
    QT_TRANSLATE_NOOP(
        "PlannerText",
        "OMPL's bidirectional RRT-Connect, stopped at its first exact solution.\nKuffner and "
        "LaValle 2000."),
};

}  // namespace

bool isListedPlannerText(const std::string& english) {
  return std::any_of(std::begin(kPlannerTexts), std::end(kPlannerTexts),
                     [&](const char* text) { return english == text; });
}

QString plannerText(const std::string& english) {
  if (!isListedPlannerText(english))
    return QString::fromStdString(english);
  return QCoreApplication::translate("PlannerText", english.c_str());
}

}  // namespace bd
