// SPDX-License-Identifier: MIT
#include "app/cli/upload_progress.h"

#include <unistd.h>

#include <algorithm>
#include <string>

namespace bd::cli {

UploadProgress::UploadProgress(std::FILE* out) : UploadProgress(out, isatty(fileno(out)) != 0) {}

UploadProgress::UploadProgress(std::FILE* out, bool terminal) : m_out(out), m_terminal(terminal) {}

UploadProgress::~UploadProgress() { finish(); }

void UploadProgress::update(int acknowledged, int total) {
  if (acknowledged == m_lastShown || total <= 0)
    return;
  m_lastShown = acknowledged;
  if (m_terminal) {
    constexpr int kWidth = 40;
    const int filled = kWidth * std::clamp(acknowledged, 0, total) / total;
    std::fprintf(m_out, "\r\033[K[%s%s] %d/%d items acknowledged",
                 std::string(filled, '#').c_str(), std::string(kWidth - filled, '.').c_str(),
                 acknowledged, total);
    m_open = true;
  } else {
    // A log gets a line per tenth of the mission, not one per item.
    const int decile = acknowledged * 10 / total;
    if (decile == m_lastDecile && acknowledged != total)
      return;
    m_lastDecile = decile;
    std::fprintf(m_out, "%d/%d items acknowledged\n", acknowledged, total);
  }
  std::fflush(m_out);
}

void UploadProgress::finish() {
  if (m_open)
    std::fprintf(m_out, "\n");
  m_open = false;
}

}  // namespace bd::cli
