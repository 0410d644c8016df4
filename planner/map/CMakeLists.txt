# Map files (ROS YAML, images, Moving AI, scenarios), atomic saves, inflation.
bulldozer_planner_library(map DEPENDS core LIBS opencv_core
  PRIVATE_LIBS opencv_imgproc opencv_imgcodecs yaml-cpp nlohmann_json::nlohmann_json)
