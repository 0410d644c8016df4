# The version header (bulldozer/version.h) every executable's --version and Help > About read:
# CMake's project version and the git revision at configure time ("unknown" when the sources are
# not a git checkout or git is missing). Re-run CMake to refresh the revision.
set(BULLDOZER_GIT_REVISION "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE revision OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE revision_result ERROR_QUIET)
  if(revision_result EQUAL 0 AND revision)
    set(BULLDOZER_GIT_REVISION "${revision}")
  endif()
endif()
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.h.in
               ${PROJECT_BINARY_DIR}/generated/bulldozer/version.h @ONLY)
add_library(bulldozer_version INTERFACE)
target_include_directories(bulldozer_version INTERFACE ${PROJECT_BINARY_DIR}/generated)
message(STATUS "Bulldozer Studio ${PROJECT_VERSION} (${BULLDOZER_GIT_REVISION})")
