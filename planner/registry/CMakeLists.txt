# The one place that knows every planner (by name) and checks parameters against it.
bulldozer_planner_library(registry DEPENDS core bulldozer baselines)
