# The planner library: plain C++20 with Eigen and OpenCV (and OpenSSL's libcrypto), no Qt anywhere.
# Each folder is a static library that links only the folders it may include (ARCHITECTURE.md), so
# the folder list reads as the architecture; tests/architecture checks that no include goes against
# these declarations and that the folders form no cycle.
#
# bulldozer_planner_library(NAME [DEPENDS folder...] [LIBS target...] [PRIVATE_LIBS target...])
# builds planner/NAME/*.cpp as bulldozer_NAME; DEPENDS are other planner folders.
function(bulldozer_planner_library name)
  cmake_parse_arguments(ARG "" "" "DEPENDS;LIBS;PRIVATE_LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  add_library(bulldozer_${name} STATIC ${sources})
  target_include_directories(bulldozer_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  set(deps "")
  foreach(dep IN LISTS ARG_DEPENDS)
    list(APPEND deps bulldozer_${dep})
  endforeach()
  target_link_libraries(bulldozer_${name} PUBLIC ${deps} ${ARG_LIBS} PRIVATE ${ARG_PRIVATE_LIBS})
  # What the layering check reads: "planner/NAME: DEP DEP ...".
  list(JOIN ARG_DEPENDS " " deps_text)
  set_property(GLOBAL APPEND PROPERTY BULLDOZER_LAYERS "planner/${name}: ${deps_text}")
endfunction()

# In dependency order, lowest first.
add_subdirectory(core)        # problem, planner interface, parameters, stop condition, geometry
add_subdirectory(map)         # map files, inflation, the distance field
add_subdirectory(paths)       # what every grid planner shares: line of sight, clearance, Dijkstra
add_subdirectory(field)       # the potential field
add_subdirectory(blocks)      # blocks and their descent
add_subdirectory(fill)        # filling the local-minimum blocks
add_subdirectory(optimizers)  # GWO and the other meta-heuristics
add_subdirectory(bulldozer)   # the Bulldozer pipeline and its stages
add_subdirectory(baselines)   # APF, adaptive APF, fluid, A*, the OMPL planners
add_subdirectory(registry)    # the one place that knows every planner
add_subdirectory(tracking)    # Kanayama tracking of a path on a unicycle
add_subdirectory(link)        # the robot link: MAVLink codec and protocol state machines
add_subdirectory(vehicle_sim) # the simulated vehicle and autopilots behind the link

# Everything, for the command line, the application and the tests.
add_library(bulldozer_planner INTERFACE)
target_link_libraries(bulldozer_planner INTERFACE bulldozer_registry bulldozer_tracking
                      bulldozer_link bulldozer_vehicle_sim)
