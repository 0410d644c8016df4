# The command line `bulldozer`.
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
list(REMOVE_ITEM CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)
add_library(bulldozer_cli STATIC ${CLI_SOURCES})
target_include_directories(bulldozer_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bulldozer_cli PUBLIC bulldozer_planner bulldozer_transport bulldozer_version Qt6::Core
                                          nlohmann_json::nlohmann_json)
add_executable(bulldozer cli/main.cpp)
target_link_libraries(bulldozer PRIVATE bulldozer_cli)
include(GNUInstallDirs)
install(TARGETS bulldozer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The robot simulator `bulldozer-robot-sim` (the vehicle side of the robot link).
file(GLOB ROBOT_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/robot_sim/*.cpp)
if(ROBOT_SIM_SOURCES)
  add_executable(bulldozer-robot-sim ${ROBOT_SIM_SOURCES})
  target_link_libraries(bulldozer-robot-sim PRIVATE bulldozer_transport bulldozer_version)
  include(GNUInstallDirs)
  install(TARGETS bulldozer-robot-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

if(BULLDOZER_BUILD_GUI)
  add_subdirectory(studio)
endif()
