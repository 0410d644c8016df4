// SPDX-License-Identifier: MIT
// Where the tests and the developer programs find the source tree, this build tree and the
// programs built in it. They are read at run time from the build tree's bulldozer-build-tree.txt
// (cmake/BuildTreePaths.cmake), found beside the running executable or in a folder above it, so
// that no compile command carries a clone's path. A missing file or key aborts with a message.
#pragma once

#include <string>
#include <string_view>

namespace bd::test {

// The source tree this build tree was configured from, and a file or folder in it
// (sourcePath("maps/map4.yaml")).
const std::string& sourceDir();
std::string sourcePath(std::string_view relative);

// This build tree, and node-mavlink's folder in it (the link interop tests).
const std::string& binaryDir();
const std::string& nodeDir();

// The programs built here; robotSimProgram() and studioProgram() are "" when they are not built
// (BULLDOZER_HAS_ROBOT_SIM / BULLDOZER_HAS_STUDIO tell at compile time).
const std::string& cliProgram();
const std::string& robotSimProgram();
const std::string& studioProgram();

// The packaging tests' tools and the configured install prefix's data directory.
const std::string& cmakeProgram();
const std::string& cpackProgram();
const std::string& installDataDir();

}  // namespace bd::test
