# What every grid planner shares: footprint line of sight, clearance, grid Dijkstra, shortcuts,
# path metrics, the narrow-passage finder and the problem checks.
bulldozer_planner_library(paths DEPENDS core map)
