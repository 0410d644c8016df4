# bulldozer-build-tree.txt: the one file that names this clone's paths (the source tree, this build
# tree, the programs built in it, the tools the packaging tests run). Programs read it at run time
# when they run inside this build tree (tests/support/build_tree.cpp for the tests and developer
# programs, widgets/mainwindow/default_paths.cpp for the application's fallback to the source
# tree's maps/), so that no compile command carries an absolute path: the objects are the same in
# every clone (ccache hits across clones) and an installed binary holds no build machine's path.
# It is never installed. Included at the end of the top-level CMakeLists.txt, once every target
# exists.
include(GNUInstallDirs)
set(lines
  "# Written by CMake (cmake/BuildTreePaths.cmake) for programs run inside this build tree."
  "source_dir=${PROJECT_SOURCE_DIR}"
  "binary_dir=${PROJECT_BINARY_DIR}"
  "node_dir=${PROJECT_BINARY_DIR}/node"
  "cmake=${CMAKE_COMMAND}"
  "cpack=${CMAKE_CPACK_COMMAND}"
  "install_data_dir=${CMAKE_INSTALL_FULL_DATADIR}/bulldozer-studio")
foreach(pair IN ITEMS cli:bulldozer studio:bulldozer-studio robot_sim:bulldozer-robot-sim)
  string(REPLACE ":" ";" pair ${pair})
  list(GET pair 0 key)
  list(GET pair 1 target)
  if(TARGET ${target})
    list(APPEND lines "${key}=$<TARGET_FILE:${target}>")
  endif()
endforeach()
list(JOIN lines "\n" content)
file(GENERATE OUTPUT ${PROJECT_BINARY_DIR}/bulldozer-build-tree.txt CONTENT "${content}\n")
