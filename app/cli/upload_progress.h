// SPDX-License-Identifier: MIT
// `bulldozer send`'s progress on stderr: items acknowledged / total, one bar redrawn with \r on a
// terminal, plain lines (every tenth of the mission and the last item) otherwise.
#pragma once

#include <cstdio>

namespace bd::cli {

class UploadProgress {
 public:
  explicit UploadProgress(std::FILE* out);
  UploadProgress(std::FILE* out, bool terminal);
  ~UploadProgress();
  void update(int acknowledged, int total);
  // Ends the bar's line (a terminal's bar stays visible above the next message).
  void finish();

 private:
  std::FILE* m_out;
  bool m_terminal;
  int m_lastShown = -1;
  int m_lastDecile = -1;
  bool m_open = false;
};

}  // namespace bd::cli
