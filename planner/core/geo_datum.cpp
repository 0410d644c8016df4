// TEMPORARY (replaced by the geo branch): minimal local tangent plane for development.
#include "planner/core/geo_datum.h"

#include <cmath>
#include <stdexcept>

#include "planner/core/input_error.h"

namespace bd {
namespace {
constexpr double kA = 6378137.0;
constexpr double kF = 1.0 / 298.257223563;
constexpr double kE2 = kF * (2 - kF);
constexpr double kDeg = M_PI / 180.0;
void ecefOf(double lat, double lon, double h, double out[3]) {
  const double s = std::sin(lat), c = std::cos(lat);
  const double n = kA / std::sqrt(1 - kE2 * s * s);
  out[0] = (n + h) * c * std::cos(lon);
  out[1] = (n + h) * c * std::sin(lon);
  out[2] = (n * (1 - kE2) + h) * s;
}
}  // namespace

GeoDatum validatedDatum(GeoDatum d, const std::string&) { return d; }
GeoDatum parseDatum(std::string_view text, const std::string& option) {
  GeoDatum d;
  if (std::sscanf(std::string(text).c_str(), "%lf,%lf,%lf", &d.latitude, &d.longitude, &d.heading) < 2)
    throw InputError(option + ": bad datum");
  return d;
}
std::string formatDatum(const GeoDatum& d) {
  char b[96];
  std::snprintf(b, sizeof b, "%.9f,%.9f,%.9g", d.latitude, d.longitude, d.heading);
  return b;
}

LocalTangentPlane::LocalTangentPlane(const GeoDatum& datum) : m_datum(datum) {
  const double lat = datum.latitude * kDeg, lon = datum.longitude * kDeg;
  ecefOf(lat, lon, 0, m_ecef0);
  const double sl = std::sin(lat), cl = std::cos(lat), so = std::sin(lon), co = std::cos(lon);
  const double r[3][3] = {{-so, co, 0}, {-sl * co, -sl * so, cl}, {cl * co, cl * so, sl}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m_r[i][j] = r[i][j];
  m_cosH = std::cos(datum.heading * kDeg);
  m_sinH = std::sin(datum.heading * kDeg);
}

GeoPoint LocalTangentPlane::toGeodetic(Point2 w) const {
  const double e = w.x * m_cosH + w.y * m_sinH, n = -w.x * m_sinH + w.y * m_cosH;
  double p[3];
  for (int j = 0; j < 3; ++j) p[j] = m_ecef0[j] + m_r[0][j] * e + m_r[1][j] * n;
  const double lon = std::atan2(p[1], p[0]);
  const double rho = std::hypot(p[0], p[1]);
  double lat = std::atan2(p[2], rho * (1 - kE2));
  for (int i = 0; i < 6; ++i) {
    const double s = std::sin(lat);
    const double nn = kA / std::sqrt(1 - kE2 * s * s);
    const double h = rho / std::cos(lat) - nn;
    lat = std::atan2(p[2], rho * (1 - kE2 * nn / (nn + h)));
  }
  return {lat / kDeg, lon / kDeg};
}

Point2 LocalTangentPlane::toMap(const GeoPoint& g) const {
  double p[3];
  ecefOf(g.latitude * kDeg, g.longitude * kDeg, 0, p);
  double d[3] = {p[0] - m_ecef0[0], p[1] - m_ecef0[1], p[2] - m_ecef0[2]};
  const double e = m_r[0][0] * d[0] + m_r[0][1] * d[1] + m_r[0][2] * d[2];
  const double n = m_r[1][0] * d[0] + m_r[1][1] * d[1] + m_r[1][2] * d[2];
  return {e * m_cosH - n * m_sinH, e * m_sinH + n * m_cosH};
}

double LocalTangentPlane::bearingFromMapTheta(double theta) const {
  return std::remainder(m_datum.heading * kDeg + M_PI / 2 - theta, 2 * M_PI);
}
double LocalTangentPlane::mapThetaFromBearing(double b) const {
  return std::remainder(m_datum.heading * kDeg + M_PI / 2 - b, 2 * M_PI);
}

}  // namespace bd
