# Filling the local-minimum blocks: the ramp fill, Priority-Flood, the trace.
bulldozer_planner_library(fill DEPENDS core field blocks)
