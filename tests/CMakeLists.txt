# Tests mirror the source tree: tests/planner/... test planner/..., and so on.
file(GLOB_RECURSE PLANNER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/planner/*_test.cpp)
# Shared test helpers (random maps, independent path checks, the build tree's paths: build_tree.h),
# also used by the benchmarks and the developer programs.
file(GLOB TEST_SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
list(FILTER TEST_SUPPORT_SOURCES EXCLUDE REGEX "_test\\.cpp$")
# The support's own tests (the random maps' checksums) run with the planner's.
file(GLOB SUPPORT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*_test.cpp)
list(APPEND PLANNER_TEST_SOURCES ${SUPPORT_TEST_SOURCES})
add_library(bulldozer_test_support STATIC ${TEST_SUPPORT_SOURCES})
target_link_libraries(bulldozer_test_support PUBLIC bulldozer_planner)
add_executable(planner_tests ${PLANNER_TEST_SOURCES})
target_link_libraries(planner_tests PRIVATE bulldozer_planner bulldozer_test_support nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
# The map tests write small PNG/BMP fixtures.
target_link_libraries(planner_tests PRIVATE opencv_imgcodecs)
gtest_discover_tests(planner_tests DISCOVERY_TIMEOUT 60)

file(GLOB_RECURSE APP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*_test.cpp)
if(NOT BULLDOZER_BUILD_GUI)
  # The application's tests read its pictures with QImage (Qt Gui, not looked for without the GUI).
  list(FILTER APP_TEST_SOURCES EXCLUDE REGEX "/app/studio/")
endif()
if(APP_TEST_SOURCES)
  add_executable(app_tests ${APP_TEST_SOURCES})
  target_link_libraries(app_tests PRIVATE bulldozer_cli bulldozer_test_support GTest::gtest GTest::gtest_main)
  target_compile_definitions(app_tests PRIVATE BULLDOZER_PROJECT_VERSION="${PROJECT_VERSION}")
  add_dependencies(app_tests bulldozer)
  if(TARGET bulldozer-robot-sim)
    target_compile_definitions(app_tests PRIVATE BULLDOZER_HAS_ROBOT_SIM)
    add_dependencies(app_tests bulldozer-robot-sim)
  endif()
  if(TARGET bulldozer-studio)
    # The application run as a user runs it (tests/app/studio), its pictures read with QImage.
    target_compile_definitions(app_tests PRIVATE BULLDOZER_HAS_STUDIO)
    target_link_libraries(app_tests PRIVATE Qt6::Gui)
    add_dependencies(app_tests bulldozer-studio)
  endif()
  gtest_discover_tests(app_tests DISCOVERY_TIMEOUT 60)
endif()

# The robot link's Qt side (transports, link session, simulator): a QCoreApplication main.
file(GLOB_RECURSE TRANSPORT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/transport/*_test.cpp)
# The Qt side's fixtures (tests/support/transport: the fault-injecting, pacing relay, the test
# vehicle, byte sinks), shared by the transport tests and the upload benchmark.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/support/transport/fault_relay.cpp)
  add_library(bulldozer_transport_test_support STATIC ${CMAKE_CURRENT_SOURCE_DIR}/support/transport/fault_relay.cpp)
  set_target_properties(bulldozer_transport_test_support PROPERTIES AUTOMOC ON)
  target_link_libraries(bulldozer_transport_test_support PUBLIC bulldozer_transport bulldozer_test_support)
endif()
if(TRANSPORT_TEST_SOURCES)
  add_executable(transport_tests ${TRANSPORT_TEST_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/transport/core_test_main.cpp)
  target_link_libraries(transport_tests PRIVATE bulldozer_transport bulldozer_transport_test_support bulldozer_test_support Qt6::Test GTest::gtest)
  gtest_discover_tests(transport_tests DISCOVERY_TIMEOUT 60)
endif()

if(BULLDOZER_BUILD_GUI)
  file(GLOB_RECURSE WIDGET_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/widgets/*_test.cpp)
  if(WIDGET_TEST_SOURCES)
    add_executable(widgets_tests ${WIDGET_TEST_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/widgets/qt_test_main.cpp)
    # bulldozer_test_support: the independent path checks, for the test planning for real.
    target_link_libraries(widgets_tests PRIVATE bulldozer_widgets bulldozer_test_support Qt6::Test GTest::gtest)
    # The animation export's test decodes what it wrote: the GIF with giflib, the MP4 with OpenCV.
    find_package(GIF REQUIRED)
    target_link_libraries(widgets_tests PRIVATE GIF::GIF opencv_videoio)
    target_compile_definitions(widgets_tests PRIVATE BULLDOZER_PROJECT_VERSION="${PROJECT_VERSION}")
    gtest_discover_tests(widgets_tests DISCOVERY_TIMEOUT 120)
    # The 3-D view on a real X server (Q3DSurface crashes under offscreen): xvfb-run, xcb, llvmpipe.
    # A missing xvfb-run is an install bug (scripts/install-deps.sh installs it): the configure
    # fails rather than the test vanishing. A skip inside the test (no xcb) reads as Skipped.
    find_program(XVFB_RUN xvfb-run)
    if(NOT XVFB_RUN)
      message(FATAL_ERROR "xvfb-run not found: the test FieldView3D.OpenGL needs it. Install the "
                          "dependencies (bash scripts/install-deps.sh: Debian package xvfb), or "
                          "configure with -DBULLDOZER_BUILD_GUI=OFF.")
    endif()
    add_test(NAME FieldView3D.OpenGL
             COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24"
                     env QT_QPA_PLATFORM=xcb $<TARGET_FILE:widgets_tests>
                     --gtest_filter=FieldView3DOpenGL.*)
    set_tests_properties(FieldView3D.OpenGL PROPERTIES TIMEOUT 120
                         SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
  endif()
endif()

# The benchmarks (tests/benchmark, BENCHMARKS.md): built, not run by ctest. Speed is measured here,
# never asserted. They stay beside the tests because they run on the tests' fixtures (the random
# maps, the pacing relay and the test vehicle).
# The micro-benchmarks (Google Benchmark): every tests/benchmark/*.cpp but the two programs below.
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/benchmark/*.cpp)
list(REMOVE_ITEM BENCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/benchmark/upload_benchmark.cpp
                               ${CMAKE_CURRENT_SOURCE_DIR}/benchmark/fill_refresh_benchmark.cpp)
if(BENCH_SOURCES)
  add_executable(planner_benchmarks ${BENCH_SOURCES})
  target_link_libraries(planner_benchmarks PRIVATE bulldozer_planner bulldozer_test_support benchmark::benchmark benchmark::benchmark_main)
endif()
# A mission upload over the pacing relay.
if(TARGET bulldozer_transport_test_support)
  add_executable(transport_upload_benchmark ${CMAKE_CURRENT_SOURCE_DIR}/benchmark/upload_benchmark.cpp)
  target_link_libraries(transport_upload_benchmark PRIVATE bulldozer_transport bulldozer_transport_test_support)
endif()
# The Fill dock's refresh on a big map.
if(BULLDOZER_BUILD_GUI)
  add_executable(fill_refresh_benchmark ${CMAKE_CURRENT_SOURCE_DIR}/benchmark/fill_refresh_benchmark.cpp)
  target_link_libraries(fill_refresh_benchmark PRIVATE bulldozer_widgets)
endif()

# The fuzz corpora replayed (FuzzCorpus.<target>): each fuzz target built again with the normal
# compiler and flags, without libFuzzer, as a plain driver (fuzz/replay_main.cpp) that feeds it
# every file of its corpus (fuzz/corpus/<target>/, where a crash's reproducer goes too). The
# targets read their input through LLVM's header-only FuzzedDataProvider (libclang-rt-14-dev, which
# scripts/install-deps.sh installs; its absence fails the configure). Not in the libFuzzer build
# (BULLDOZER_FUZZ), which builds the same sources as fuzzers.
if(NOT BULLDOZER_FUZZ)
  include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz/targets.cmake)
  file(GLOB FUZZED_DATA_PROVIDER_CANDIDATES
       /usr/lib/llvm-*/lib/clang/*/include/fuzzer/FuzzedDataProvider.h)
  if(NOT FUZZED_DATA_PROVIDER_CANDIDATES)
    message(FATAL_ERROR "fuzzer/FuzzedDataProvider.h not found (looked in /usr/lib/llvm-*): the "
                        "fuzz corpus replay (FuzzCorpus.*) needs it. Install the dependencies (bash "
                        "scripts/install-deps.sh: Debian package libclang-rt-14-dev).")
  endif()
  list(SORT FUZZED_DATA_PROVIDER_CANDIDATES COMPARE NATURAL ORDER DESCENDING)  # the newest first
  list(GET FUZZED_DATA_PROVIDER_CANDIDATES 0 FUZZED_DATA_PROVIDER_H)
  get_filename_component(FUZZED_DATA_PROVIDER_DIR ${FUZZED_DATA_PROVIDER_H} DIRECTORY)
  get_filename_component(FUZZED_DATA_PROVIDER_DIR ${FUZZED_DATA_PROVIDER_DIR} DIRECTORY)
  add_library(bulldozer_fuzz_replay_main STATIC ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/replay_main.cpp)
  foreach(target IN LISTS BULLDOZER_FUZZ_TARGETS)
    add_executable(${target}_replay ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/${target}_fuzz.cpp)
    # -idirafter: only the one header is taken from LLVM's include directory, never its
    # compiler-specific headers (stddef.h, ...), which come first in gcc's own search path.
    target_compile_options(${target}_replay PRIVATE -idirafter ${FUZZED_DATA_PROVIDER_DIR})
    target_link_libraries(${target}_replay PRIVATE bulldozer_fuzz_replay_main bulldozer_planner)
    add_test(NAME FuzzCorpus.${target}
             COMMAND ${target}_replay ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${target})
    set_tests_properties(FuzzCorpus.${target} PROPERTIES TIMEOUT 120)
  endforeach()
endif()

# The translations: no unfinished or obsolete entry in translations/*.ts, and no string in the
# sources that a .ts lacks (lupdate run into a temporary copy; Qt 6's lupdate, qt6-l10n-tools).
# A missing lupdate is an install bug (qt6-l10n-tools, scripts/install-deps.sh): the configure fails.
if(BULLDOZER_BUILD_GUI)
  if(NOT EXISTS /usr/lib/qt6/bin/lupdate)
    message(FATAL_ERROR "/usr/lib/qt6/bin/lupdate not found: the test Translations.CompleteAndCurrent "
                        "needs Qt 6's lupdate. Install the dependencies (bash scripts/install-deps.sh: "
                        "Debian package qt6-l10n-tools), or configure with -DBULLDOZER_BUILD_GUI=OFF.")
  endif()
  add_test(NAME Translations.CompleteAndCurrent
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/i18n/check_translations.sh ${PROJECT_SOURCE_DIR})
endif()

# The packaging tests (tests/packaging): install this build tree into a temporary prefix and run the
# installed programs, build its .deb with CPack and check it (dpkg-deb, lintian), validate the
# desktop entry, the metainfo and the MIME types. Their own executable.
file(GLOB PACKAGING_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/packaging/*_test.cpp)
if(PACKAGING_TEST_SOURCES AND TARGET bulldozer-studio)
  add_executable(packaging_tests ${PACKAGING_TEST_SOURCES})
  target_link_libraries(packaging_tests PRIVATE bulldozer_planner bulldozer_test_support Qt6::Gui GTest::gtest
                                                GTest::gtest_main)
  target_compile_definitions(packaging_tests PRIVATE BULLDOZER_HAS_STUDIO)
  # `cmake --install` needs everything it installs built.
  add_dependencies(packaging_tests bulldozer bulldozer-studio bulldozer-robot-sim)
  gtest_discover_tests(packaging_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()

# The layering (ARCHITECTURE.md): no planner folder includes one it does not declare, no cycle
# among the folders of planner/, transport/, widgets/ or app/; and the check catches each kind.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME Architecture.Layers
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_layers.py
                 --source ${PROJECT_SOURCE_DIR} --layers ${PROJECT_BINARY_DIR}/planner-layers.txt)
add_test(NAME Architecture.LayersCheckCatchesEachViolation
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_layers.py --self-test)
