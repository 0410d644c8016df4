# Tracking a path: corner smoothing, reference trajectory, Kanayama controller, unicycle, metrics.
bulldozer_planner_library(tracking DEPENDS core map PRIVATE_LIBS opencv_imgproc nlohmann_json::nlohmann_json)
