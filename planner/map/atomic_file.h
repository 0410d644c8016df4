// SPDX-License-Identifier: MIT
// Safe saving: the content goes to a temporary file in the target's directory, which is then
// renamed over the target, so a failed save never damages the previous file.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace bd {

// Throws InputError naming `path` when the temporary file cannot be written or renamed; the
// previous file at `path` is then left as it was and no temporary file remains.
void writeFileAtomically(const std::string& path, std::string_view content);

// Several files that belong together (a ROS YAML and its image): every temporary file is written
// first; only when all succeeded are they renamed, in order (put the file that references the
// others last).
struct PendingFile {
  std::string path;
  std::string content;
};
void writeFilesAtomically(const std::vector<PendingFile>& files);

// Fault injection, for the tests: while on, every temporary file's content is written to
// /dev/full instead (Linux's always-full device: a write fails with ENOSPC exactly as on a full
// disk), so every save fails the way it fails on a full disk ("No space left on device"). The
// environment variable BULLDOZER_TEST_FULL_DISK=1 turns it on for a whole process, which is how the
// command-line and application tests reach `bulldozer` and `bulldozer-studio`.
void setFullDiskForTesting(bool on);

}  // namespace bd
