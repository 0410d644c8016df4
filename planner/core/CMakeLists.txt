# Problem, planner interface, parameters, stop condition, geometry, the occupancy grid and its datum.
bulldozer_planner_library(core LIBS Eigen3::Eigen opencv_core)
