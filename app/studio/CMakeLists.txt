# The application `bulldozer-studio`: main.cpp and its options; the screenshot, benchmark and
# recovery hooks its command line reaches are the harness library beside it (harness/).
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
  return()
endif()
add_subdirectory(harness)
add_executable(bulldozer-studio main.cpp studio_options.h)
target_link_libraries(bulldozer-studio PRIVATE bulldozer_studio_harness bulldozer_widgets)
include(GNUInstallDirs)
install(TARGETS bulldozer-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/maps DESTINATION ${CMAKE_INSTALL_DATADIR}/bulldozer-studio OPTIONAL)
