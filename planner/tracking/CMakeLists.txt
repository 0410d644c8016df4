# Tracking a path: corner smoothing, reference trajectory, Kanayama controller, unicycle, metrics.
bulldozer_planner_library(tracking DEPENDS core map PRIVATE_LIBS nlohmann_json::nlohmann_json)
