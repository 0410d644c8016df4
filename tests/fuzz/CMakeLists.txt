# libFuzzer targets (ISSUE15, "Fuzzing"): one executable per parser / state machine, built only with
# -DBULLDOZER_FUZZ=ON and clang. scripts/fuzz.sh configures a separate build-fuzz/ with the whole
# build compiled under -fsanitize=address,undefined,fuzzer-no-link (so the planner library is
# instrumented too) and runs every target on a copy of its seed corpus (corpus/<target>/).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "BULLDOZER_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++ "
                      "(scripts/fuzz.sh does; scripts/install-deps.sh installs clang)")
endif()
if(NOT CMAKE_CXX_FLAGS MATCHES "fuzzer-no-link")
  message(WARNING "BULLDOZER_FUZZ: CMAKE_CXX_FLAGS lacks -fsanitize=fuzzer-no-link; the planner "
                  "library is not coverage-instrumented (use scripts/fuzz.sh)")
endif()

include(${CMAKE_CURRENT_SOURCE_DIR}/targets.cmake)

foreach(target IN LISTS BULLDOZER_FUZZ_TARGETS)
  add_executable(${target}_fuzz ${target}_fuzz.cpp)
  target_link_libraries(${target}_fuzz PRIVATE bulldozer_planner)
  target_compile_options(${target}_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  list(APPEND BULLDOZER_FUZZ_EXECUTABLES ${target}_fuzz)
endforeach()
add_custom_target(fuzz_targets DEPENDS ${BULLDOZER_FUZZ_EXECUTABLES})

# The seed corpora's generator (run by hand, its output committed): not a fuzz target.
add_executable(make_fuzz_seeds make_seeds.cpp)
target_link_libraries(make_fuzz_seeds PRIVATE bulldozer_planner opencv_imgcodecs)
target_link_options(make_fuzz_seeds PRIVATE -fsanitize=address,undefined)
