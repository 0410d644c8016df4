// SPDX-License-Identifier: MIT
// The mean distance over a rectangle of pixel centres by a Taylor expansion around its centre.
//
// Let f(p) = |p - g|, c the rectangle's centre, d = |c - g|, u = (c - g) / d, and delta = p - c for
// the pixel centres p (a symmetric lattice: delta runs over {-(nx-1)/2 .. (nx-1)/2} x {-(ny-1)/2 ..
// (ny-1)/2}). Along a line in direction e, f(t) = sqrt(t^2 + h^2), and by induction
//   d^n f / dt^n = |p - g|^(1-n) Q_n(s),  s = e . (p - g) / |p - g|,
//   Q_1 = s,  Q_{n+1} = (1 - n) s Q_n + (1 - s^2) Q_n'
// (Q_2 = 1 - s^2, Q_3 = -3 s (1 - s^2), ...). Taylor's theorem along the segment from c to p:
//   f(c + delta) = sum_{n=0..9} d^(1-n) |delta|^n Q_n(e . u) / n! + R,   e = delta / |delta|,
//   |R| = |delta|^10 |xi - g|^(-9) |Q_10(.)| / 10! <= K10 rho^10 / (10! (d - rho)^9)
// for some xi on the segment (|xi - g| >= d - |delta| >= d - rho > 0), K10 >= max |Q_10| on
// [-1, 1] (the test checks 99225 <= 1e5 by a grid with a Lipschitz margin). |delta|^n Q_n(e . u)
// is a homogeneous polynomial of degree n in delta (Q_n has n's parity), so the lattice mean of the
// odd terms vanishes and the even ones are sums of the 1-D lattice moments Mx[i] My[j] (the lattice
// is a product): term n = d^(1-n) P_n(t), P_n a polynomial of degree n / 2 in t = ux^2 (uy^2 = 1 -
// t), computed once per shape. So the mean is d (1 + P_2/d^2 + P_4/d^4 + P_6/d^6 + P_8/d^8) within
// the remainder bound. Near the goal, where the bound is above the tolerance, the pixels are
// summed directly.
#include "planner/field/distance_means.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/core/input_error.h"

namespace bd {
namespace {

double binomial(int n, int k) {
  double b = 1.0;
  for (int i = 1; i <= k; ++i)
    b = b * (n - k + i) / i;
  return b;
}

double factorial(int n) {
  double f = 1.0;
  for (int i = 2; i <= n; ++i)
    f *= i;
  return f;
}

// Central moments mean(delta^p), p = 0..10, of the lattice {-(n-1)/2 .. (n-1)/2}.
std::vector<double> latticeMoments(int n) {
  std::vector<double> m(11, 0.0);
  for (int i = 0; i < n; ++i) {
    const double delta = i - (n - 1) / 2.0;
    double power = 1.0;
    for (int p = 0; p <= 10; ++p, power *= delta)
      m[p] += power;
  }
  for (double& v : m)
    v /= n;
  return m;
}

// The coefficients of P_n(t) (index the power of t), n even: the lattice mean of
// |delta|^n Q_n(e . u) / n! with ux^2 = t, uy^2 = 1 - t.
std::vector<double> termPolynomial(int n, const std::vector<double>& mx,
                                   const std::vector<double>& my) {
  const std::vector<double> q = DistanceMean::derivativePolynomial(n);
  std::vector<double> p(n / 2 + 1, 0.0);
  for (int k = 0; k <= n; k += 2) {  // |delta|^n s^k = (delta . u)^k |delta|^(n-k)
    if (q[k] == 0.0)
      continue;
    const int m = (n - k) / 2;
    for (int j = 0; j <= k; j += 2) {  // (delta . u)^k: ux^j uy^(k-j) dx^j dy^(k-j), j even
      double moment = 0.0;             // mean of dx^j dy^(k-j) (dx^2 + dy^2)^m
      for (int l = 0; l <= m; ++l)
        moment += binomial(m, l) * mx[j + 2 * l] * my[k - j + 2 * (m - l)];
      const double c = q[k] * binomial(k, j) * moment / factorial(n);
      const int b = (k - j) / 2;  // t^(j/2) (1 - t)^b
      for (int i = 0; i <= b; ++i)
        p[j / 2 + i] += c * binomial(b, i) * (i % 2 ? -1.0 : 1.0);
    }
  }
  return p;
}

template <int N>
double horner(const double (&c)[N], double t) {
  double v = c[N - 1];
  for (int i = N - 2; i >= 0; --i)
    v = v * t + c[i];
  return v;
}

}  // namespace

std::vector<double> DistanceMean::derivativePolynomial(int n) {
  std::vector<double> q{0.0, 1.0};  // Q_1 = s
  for (int k = 1; k < n; ++k) {
    std::vector<double> next(k + 2, 0.0);
    for (int i = 0; i <= k; ++i) {
      next[i + 1] += (1 - k) * q[i];   // (1 - k) s Q_k
      if (i >= 1) {                    // (1 - s^2) Q_k'
        next[i - 1] += i * q[i];
        next[i + 1] -= i * q[i];
      }
    }
    q = std::move(next);
  }
  q.resize(n + 1, 0.0);
  return q;
}

DistanceMean::DistanceMean(int nx, int ny, double relativeTolerance) : m_nx(nx), m_ny(ny) {
  if (nx < 1 || ny < 1)
    throw InputError("distance mean: the rectangle needs at least one pixel");
  const std::vector<double> mx = latticeMoments(nx), my = latticeMoments(ny);
  auto copy = [](const std::vector<double>& from, double* to) {
    std::copy(from.begin(), from.end(), to);
  };
  copy(termPolynomial(2, mx, my), m_p2);
  copy(termPolynomial(4, mx, my), m_p4);
  copy(termPolynomial(6, mx, my), m_p6);
  copy(termPolynomial(8, mx, my), m_p8);
  m_rho = std::hypot((nx - 1) / 2.0, (ny - 1) / 2.0);
  m_remainderFactor = kK10 * std::pow(m_rho, 10) / factorial(10);
  if (m_remainderFactor == 0.0)
    return;  // one pixel: the mean is d itself
  // The bound / d decreases with d: bisect for where it meets the tolerance.
  auto accepted = [&](double d) { return remainderBound(d) <= relativeTolerance * d; };
  double lo = m_rho, hi = 2.0 * m_rho + 1.0;
  while (!accepted(hi))
    hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-9 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (accepted(mid) ? hi : lo) = mid;
  }
  m_directRadius = hi;
}

double DistanceMean::remainderBound(double d) const {
  if (m_remainderFactor == 0.0)
    return 0.0;
  if (!(d > m_rho))
    return std::numeric_limits<double>::infinity();
  return m_remainderFactor / std::pow(d - m_rho, 9);
}

double DistanceMean::expansion(double dx, double dy) const {
  const double d2 = dx * dx + dy * dy;
  const double d = std::sqrt(d2);
  const double t = dx * dx / d2, inv = 1.0 / d2;
  const double sum =
      horner(m_p2, t) + inv * (horner(m_p4, t) + inv * (horner(m_p6, t) + inv * horner(m_p8, t)));
  return d + d * inv * sum;
}

double DistanceMean::direct(int x0, int y0, int nx, int ny, Point2 goal) {
  double sum = 0.0;
  for (int y = y0; y < y0 + ny; ++y) {
    const double dy = y + 0.5 - goal.y;
    for (int x = x0; x < x0 + nx; ++x) {
      const double dx = x + 0.5 - goal.x;
      sum += std::sqrt(dx * dx + dy * dy);
    }
  }
  return sum / (double(nx) * ny);
}

double DistanceMean::mean(int x0, int y0, Point2 goal) const {
  const double dx = x0 + m_nx * 0.5 - goal.x, dy = y0 + m_ny * 0.5 - goal.y;
  const double d2 = dx * dx + dy * dy;
  if (d2 == 0.0 || d2 <= m_directRadius * m_directRadius)
    return direct(x0, y0, m_nx, m_ny, goal);
  return expansion(dx, dy);
}

std::vector<double> meanDistancePerBlock(int width, int height, int blockSize, Point2 goal) {
  if (blockSize < 1)
    throw InputError("block size must be >= 1 pixel, got " + std::to_string(blockSize));
  const int cols = (width + blockSize - 1) / blockSize, rows = (height + blockSize - 1) / blockSize;
  std::vector<double> out(static_cast<std::size_t>(rows) * cols);
  if (out.empty())
    return out;
  // At most four shapes: full blocks, the last column's, the last row's and the corner's.
  const int lastW = width - (cols - 1) * blockSize, lastH = height - (rows - 1) * blockSize;
  const int fullW = cols > 1 ? blockSize : lastW, fullH = rows > 1 ? blockSize : lastH;
  const DistanceMean full(fullW, fullH), right(lastW, fullH), bottom(fullW, lastH),
      corner(lastW, lastH);
  for (int r = 0; r < rows; ++r) {
    const bool lastRow = r == rows - 1;
    const DistanceMean& inner = lastRow ? bottom : full;
    const DistanceMean& edge = lastRow ? corner : right;
    double* row = &out[static_cast<std::size_t>(r) * cols];
    for (int c = 0; c + 1 < cols; ++c)
      row[c] = inner.mean(c * blockSize, r * blockSize, goal);
    row[cols - 1] = edge.mean((cols - 1) * blockSize, r * blockSize, goal);
  }
  return out;
}

}  // namespace bd
