# The planners the paper compares with: APF, adaptive APF, fluid, A*, and OMPL's PRM and RRT.
find_package(ompl REQUIRED)  # Debian's package gives variables, not targets.
bulldozer_planner_library(baselines DEPENDS core map paths field PRIVATE_LIBS ${OMPL_LIBRARIES})
target_include_directories(bulldozer_baselines SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
