cmake_minimum_required(VERSION 3.25)
project(BulldozerStudio VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BULLDOZER_BUILD_GUI "Build the Qt widgets and the bulldozer-studio application" ON)
# libFuzzer targets for the parsers and the link (tests/fuzz, clang only; scripts/fuzz.sh).
option(BULLDOZER_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)

# The planner library's dependencies (no Qt).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

# The command line and the application use Qt 6.
find_package(Qt6 REQUIRED COMPONENTS Core)
# The robot link's transports (serial port, UDP): Qt Serial Port and Qt Network, no widgets.
find_package(Qt6 REQUIRED COMPONENTS SerialPort Network)
# Qt Test: the transport tests use it even without the GUI (BULLDOZER_BUILD_GUI=OFF).
find_package(Qt6 REQUIRED COMPONENTS Test)
# Qt Test hands every object that links it QT_TESTCASE_BUILDDIR and QT_TESTCASE_SOURCEDIR, the
# target's absolute folders, for QFINDTESTDATA and QTEST_MAIN, which no test here uses: dropped, so
# that no compile command carries the clone's path (tests find it in build_tree.h).
get_target_property(qt_test_definitions Qt6::Test INTERFACE_COMPILE_DEFINITIONS)
list(FILTER qt_test_definitions EXCLUDE REGEX "^QT_TESTCASE_")
set_target_properties(Qt6::Test PROPERTIES INTERFACE_COMPILE_DEFINITIONS "${qt_test_definitions}")
if(BULLDOZER_BUILD_GUI)
  find_package(Qt6 REQUIRED COMPONENTS Gui Widgets PrintSupport Svg)
endif()

find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

enable_testing()
include(GoogleTest)

# bulldozer/version.h: the version and git revision (cmake/Version.cmake).
include(cmake/Version.cmake)

add_subdirectory(planner)
add_subdirectory(transport)
if(BULLDOZER_BUILD_GUI)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)
add_subdirectory(tests)
# Developer programs (they use the tests' shared support: random maps, the build tree's paths).
add_subdirectory(tools)

# The planner's declared folder dependencies (planner/CMakeLists.txt), for the layering check
# (tools/check_layers.py, run by ctest as Architecture.Layers).
get_property(BULLDOZER_LAYERS GLOBAL PROPERTY BULLDOZER_LAYERS)
list(JOIN BULLDOZER_LAYERS "\n" BULLDOZER_LAYERS_TEXT)
file(WRITE ${PROJECT_BINARY_DIR}/planner-layers.txt "${BULLDOZER_LAYERS_TEXT}\n")
if(BULLDOZER_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# Desktop integration (icons, desktop entry, AppStream metainfo, MIME types) and the Debian package.
if(BULLDOZER_BUILD_GUI)
  add_subdirectory(resources)
endif()
add_subdirectory(packaging)

# The paths of this clone, for programs run inside this build tree (cmake/BuildTreePaths.cmake).
include(cmake/BuildTreePaths.cmake)
