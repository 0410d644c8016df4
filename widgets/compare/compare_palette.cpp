// SPDX-License-Identifier: MIT
#include "widgets/compare/compare_palette.h"

#include <array>

namespace bd {

namespace {

const std::array<QColor, 8> kOkabeIto = {
    QColor(0x00, 0x72, 0xB2),  // blue
    QColor(0xD5, 0x5E, 0x00),  // vermillion
    QColor(0x00, 0x9E, 0x73),  // bluish green
    QColor(0xCC, 0x79, 0xA7),  // reddish purple
    QColor(0xE6, 0x9F, 0x00),  // orange
    QColor(0x56, 0xB4, 0xE9),  // sky blue
    QColor(0x00, 0x00, 0x00),  // black
    QColor(0xF0, 0xE4, 0x42),  // yellow
};

}  // namespace

QColor comparePathColour(int index) {
  const int n = static_cast<int>(kOkabeIto.size());
  return kOkabeIto[static_cast<std::size_t>(((index % n) + n) % n)];
}

Qt::PenStyle comparePathStyle(int index) {
  const int round = index / static_cast<int>(kOkabeIto.size());
  return round <= 0 ? Qt::SolidLine : round == 1 ? Qt::DashLine : Qt::DotLine;
}

}  // namespace bd
