# Developer programs, not tests and not shipped: run by hand or by scripts/, built with the rest.
# path_dump: every path of the property test's maps, for comparing two versions
# (scripts/compare-paths.sh).
add_executable(bulldozer_path_dump path_dump.cpp)
target_link_libraries(bulldozer_path_dump PRIVATE bulldozer_planner bulldozer_test_support)
# recording_bench: solve() with and without recording the path construction, timed.
add_executable(bulldozer_recording_bench recording_bench.cpp)
target_link_libraries(bulldozer_recording_bench PRIVATE bulldozer_planner bulldozer_test_support)
# stage_cpu_bench: warm CPU time of the default stages against --stages paper (BENCHMARKS.md, #25).
add_executable(bulldozer_stage_cpu_bench stage_cpu_bench.cpp)
target_link_libraries(bulldozer_stage_cpu_bench PRIVATE bulldozer_planner bulldozer_test_support)
if(TARGET bulldozer_widgets)
  # render_field_views: the field views of one fill to PNG (see its header).
  add_executable(fieldview_render render_field_views.cpp)
  target_link_libraries(fieldview_render PRIVATE bulldozer_widgets)
endif()
