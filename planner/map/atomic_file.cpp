// SPDX-License-Identifier: MIT
#include "planner/map/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "planner/core/input_error.h"

namespace bd {

namespace {

namespace fs = std::filesystem;

std::string temporaryNameFor(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  const fs::path target(path);
  // (appended piece by piece: GCC 12 warns falsely (-Wrestrict) about "." + std::string)
  std::string name(".");
  name += target.filename().string();
  name += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  return (target.parent_path() / name).string();
}

std::atomic<int>& fullDisk() {
  static std::atomic<int> on{[] {
    const char* env = std::getenv("BULLDOZER_TEST_FULL_DISK");
    return env != nullptr && std::string_view(env) == "1" ? 1 : 0;
  }()};
  return on;
}

// Writes and flushes `content` to `tmp`; returns an error text, empty on success.
std::string writeTemporary(const std::string& tmp, std::string_view content) {
  // (With the full-disk fault the temporary file is never created: nothing to remove but `tmp`.)
  std::FILE* f = std::fopen(fullDisk() ? "/dev/full" : tmp.c_str(), "wb");
  if (f == nullptr)
    return std::strerror(errno);
  std::string error;
  if (!content.empty() && std::fwrite(content.data(), 1, content.size(), f) != content.size()) {
    error = std::strerror(errno);
  }
  if (error.empty() && std::fflush(f) != 0)
    error = std::strerror(errno);
  if (error.empty() && ::fsync(::fileno(f)) != 0)
    error = std::strerror(errno);
  if (std::fclose(f) != 0 && error.empty())
    error = std::strerror(errno);
  if (!error.empty())
    std::remove(tmp.c_str());
  return error;
}

}  // namespace

void setFullDiskForTesting(bool on) {
  fullDisk() = on ? 1 : 0;
}

void writeFileAtomically(const std::string& path, std::string_view content) {
  writeFilesAtomically({PendingFile{path, std::string(content)}});
}

void writeFilesAtomically(const std::vector<PendingFile>& files) {
  std::vector<std::string> temporaries;
  auto removeTemporaries = [&temporaries] {
    for (const auto& t : temporaries)
      std::remove(t.c_str());
  };
  for (const auto& file : files) {
    if (file.path.empty()) {
      removeTemporaries();
      throw InputError("cannot save: empty file name");
    }
    if (fs::is_directory(file.path)) {
      removeTemporaries();
      throw InputError(file.path + ": cannot save: is a directory");
    }
    const std::string tmp = temporaryNameFor(file.path);
    const std::string error = writeTemporary(tmp, file.content);
    if (!error.empty()) {
      removeTemporaries();
      throw InputError(file.path + ": cannot save (" + error + ")");
    }
    temporaries.push_back(tmp);
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::error_code ec;
    fs::rename(temporaries[i], files[i].path, ec);
    if (ec) {
      for (std::size_t j = i; j < temporaries.size(); ++j)
        std::remove(temporaries[j].c_str());
      throw InputError(files[i].path + ": cannot save (" + ec.message() + ")");
    }
  }
}

}  // namespace bd
