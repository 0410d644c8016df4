# The planner library: plain C++20 with Eigen and OpenCV (and OpenSSL's libcrypto), no Qt anywhere.
file(GLOB_RECURSE PLANNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(bulldozer_planner STATIC ${PLANNER_SOURCES})
target_include_directories(bulldozer_planner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bulldozer_planner
  PUBLIC Eigen3::Eigen opencv_core opencv_imgproc
  PRIVATE opencv_imgcodecs yaml-cpp nlohmann_json::nlohmann_json Threads::Threads)

# OMPL (the sampling-based baselines): Debian's package gives variables, not targets.
find_package(ompl REQUIRED)
target_include_directories(bulldozer_planner SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(bulldozer_planner PRIVATE ${OMPL_LIBRARIES})

# MAVLink 2 signing (planner/link/signing.cpp): SHA-256 and random keys from OpenSSL's libcrypto.
find_package(OpenSSL REQUIRED)
target_link_libraries(bulldozer_planner PRIVATE OpenSSL::Crypto)
