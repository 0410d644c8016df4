// SPDX-License-Identifier: MIT
// build_tree.h's paths as QString, for the tests that hand them to Qt.
#pragma once

#include <QString>
#include <string>
#include <string_view>

#include "tests/support/build_tree.h"

namespace bd::test {

inline QString qSourcePath(std::string_view relative) {
  return QString::fromStdString(sourcePath(relative));
}
inline QString qPath(const std::string& path) {
  return QString::fromStdString(path);
}

}  // namespace bd::test
