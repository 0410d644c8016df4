# GWO and the other meta-heuristics the paper compares (PSO, GA, ABC), with their history.
bulldozer_planner_library(optimizers DEPENDS core)
