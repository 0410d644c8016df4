// SPDX-License-Identifier: MIT
#include "planner/paths/clearance_cost.h"

#include <algorithm>
#include <cmath>

namespace bd {

ClearanceCost::ClearanceCost(const ClearanceField& field, double wantPx)
    : m_field(&field), m_wantPx(wantPx) {
  if (!active())
    return;
  m_weights = Grid2D<float>(field.width(), field.height(), 1.f);
  for (int r = 0; r < field.height(); ++r)
    for (int c = 0; c < field.width(); ++c)
      m_weights(c, r) = static_cast<float>(1.0 + kWeight * lack({c, r}));
}

double ClearanceCost::lack(Cell c) const {
  return active() ? std::max(0.0, m_wantPx - m_field->ofPixel(c)) : 0.0;
}

bool ClearanceCost::comfortable(Point2 a, Point2 b) const {
  return !active() || m_field->ofSegment(a, b) >= m_wantPx;
}

double ClearanceCost::segment(Point2 a, Point2 b) const {
  const double length = distance(a, b);
  if (!active())
    return length;
  const int n = std::max(1, static_cast<int>(std::ceil(length / 0.25)));
  double sum = 0.0;
  for (int k = 0; k <= n; ++k)
    sum += lack(cellOf(a + (b - a) * (double(k) / n)));
  return length * (1.0 + kWeight * sum / (n + 1));
}

double ClearanceCost::path(const Path& p) const {
  double total = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i)
    total += segment(p[i - 1], p[i]);
  return total;
}

}  // namespace bd
