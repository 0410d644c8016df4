// SPDX-License-Identifier: MIT
#include "tests/support/build_tree.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <system_error>

namespace bd::test {

namespace {

namespace fs = std::filesystem;

constexpr const char* kFileName = "bulldozer-build-tree.txt";

// The key=value lines of the first bulldozer-build-tree.txt in the running executable's folder or
// a folder above it that names that folder as its binary_dir (a copied file is not taken).
std::map<std::string, std::string> readBuildTree() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (error) {
    std::fprintf(stderr, "build_tree: cannot read /proc/self/exe: %s\n", error.message().c_str());
    std::abort();
  }
  for (fs::path dir = exe.parent_path(); !dir.empty(); dir = dir.parent_path()) {
    std::ifstream in(dir / kFileName);
    std::map<std::string, std::string> values;
    for (std::string line; std::getline(in, line);) {
      const auto eq = line.find('=');
      if (!line.empty() && line.front() != '#' && eq != std::string::npos)
        values[line.substr(0, eq)] = line.substr(eq + 1);
    }
    if (!values.empty() && fs::equivalent(values["binary_dir"], dir, error))
      return values;
    if (dir == dir.root_path())
      break;
  }
  std::fprintf(stderr, "build_tree: no %s above %s (run the tests inside their build tree)\n",
               kFileName, exe.c_str());
  std::abort();
}

const std::string& value(const std::string& key, bool required = true) {
  static const std::map<std::string, std::string> values = readBuildTree();
  static const std::string none;
  const auto it = values.find(key);
  if (it != values.end())
    return it->second;
  if (required) {
    std::fprintf(stderr, "build_tree: %s names no %s\n", kFileName, key.c_str());
    std::abort();
  }
  return none;
}

}  // namespace

const std::string& sourceDir() {
  return value("source_dir");
}
std::string sourcePath(std::string_view relative) {
  return sourceDir() + "/" + std::string(relative);
}
const std::string& binaryDir() {
  return value("binary_dir");
}
const std::string& nodeDir() {
  return value("node_dir");
}
const std::string& cliProgram() {
  return value("cli");
}
const std::string& robotSimProgram() {
  return value("robot_sim", false);
}
const std::string& studioProgram() {
  return value("studio", false);
}
const std::string& cmakeProgram() {
  return value("cmake");
}
const std::string& cpackProgram() {
  return value("cpack");
}
const std::string& installDataDir() {
  return value("install_data_dir");
}

}  // namespace bd::test
