// SPDX-License-Identifier: MIT
// `bulldozer send`'s progress output: a bar redrawn with \r on a terminal, plain lines otherwise.
#include "app/cli/upload_progress.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

namespace bd::cli {
namespace {

std::string drawn(bool terminal, int total) {
  std::FILE* out = std::tmpfile();
  {
    UploadProgress progress(out, terminal);
    for (int acknowledged = 0; acknowledged <= total; ++acknowledged)
      progress.update(acknowledged, total);
  }
  std::rewind(out);
  std::string text;
  for (int c = std::fgetc(out); c != EOF; c = std::fgetc(out))
    text += static_cast<char>(c);
  std::fclose(out);
  return text;
}

TEST(UploadProgress, ATerminalGetsOneBarRedrawnInPlace) {
  const std::string text = drawn(true, 50);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\r'), 51);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1);  // the bar's line ends once
  EXPECT_NE(text.find("[" + std::string(40, '#') + "] 50/50 items acknowledged\n"),
            std::string::npos);
  EXPECT_NE(text.find("[" + std::string(20, '#') + std::string(20, '.') + "] 25/50"),
            std::string::npos);
}

TEST(UploadProgress, ALogGetsALinePerTenthAndTheLastItem) {
  const std::string text = drawn(false, 1000);
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 11);  // 0, 100, ..., 1000
  EXPECT_NE(text.find("0/1000 items acknowledged\n100/1000"), std::string::npos);
  EXPECT_NE(text.find("1000/1000 items acknowledged\n"), std::string::npos);
}

}  // namespace
}  // namespace bd::cli
