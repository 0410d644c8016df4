// SPDX-License-Identifier: MIT
#include "planner/core/geo_datum.h"

#include <array>
#include <charconv>
#include <cmath>
#include <numbers>
#include <vector>

#include "planner/core/input_error.h"

namespace bd {

namespace {

// WGS-84.
constexpr double kA = 6378137.0;
constexpr double kF = 1.0 / 298.257223563;
constexpr double kE2 = kF * (2.0 - kF);  // first eccentricity squared

constexpr double kPi = std::numbers::pi;
constexpr double kMaxLatitude = 89.9;

using Vec3 = std::array<double, 3>;

double radians(double degrees) {
  return degrees * kPi / 180.0;
}
double degrees(double radians) {
  return radians * 180.0 / kPi;
}

double dot(const double (&a)[3], const Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// x wrapped into [0, period).
double wrapPositive(double x, double period) {
  double r = std::fmod(x, period);
  if (r < 0.0)
    r += period;
  return r >= period ? 0.0 : r;  // -tiny + period rounds to period
}

// x wrapped into (-half, half].
double wrapSigned(double x, double half) {
  const double r = wrapPositive(x + half, 2.0 * half) - half;
  return r == -half ? half : r;
}

// Prime vertical radius of curvature at geodetic latitude `lat` (radians).
double primeVerticalRadius(double lat) {
  const double s = std::sin(lat);
  return kA / std::sqrt(1.0 - kE2 * s * s);
}

// The ellipsoid's point (height 0) at geodetic latitude / longitude (radians).
Vec3 surfacePoint(double lat, double lon) {
  const double n = primeVerticalRadius(lat);
  return {n * std::cos(lat) * std::cos(lon), n * std::cos(lat) * std::sin(lon),
          n * (1.0 - kE2) * std::sin(lat)};
}

// The outward ellipsoid normal (unit) at geodetic latitude / longitude (radians).
Vec3 surfaceNormal(double lat, double lon) {
  return {std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)};
}

// ECEF -> geodetic latitude (radians) by the fixed point lat = atan2(z + e^2 N(lat) sin lat, p):
// it contracts by about e^2 (0.0067) per step near the surface, so 1e-15 rad takes 6 to 8 steps,
// and it has no 1/cos(lat) (unlike the form through the height), so it holds near the poles too.
double geodeticLatitude(const Vec3& ecef) {
  const double p = std::hypot(ecef[0], ecef[1]);
  double lat = std::atan2(ecef[2], p * (1.0 - kE2));
  for (int i = 0; i < 20; ++i) {
    const double next = std::atan2(ecef[2] + kE2 * primeVerticalRadius(lat) * std::sin(lat), p);
    const bool converged = std::abs(next - lat) < 1e-15;
    lat = next;
    if (converged)
      break;
  }
  return lat;
}

std::string numberText(double value) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  (void)ec;
  return std::string(buffer, end);
}

std::string_view trimmed(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos)
    return {};
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

std::vector<std::string_view> splitCommas(std::string_view text) {
  std::vector<std::string_view> parts;
  std::size_t begin = 0;
  for (std::size_t comma; (comma = text.find(',', begin)) != std::string_view::npos;) {
    parts.push_back(trimmed(text.substr(begin, comma - begin)));
    begin = comma + 1;
  }
  parts.push_back(trimmed(text.substr(begin)));
  return parts;
}

// A finite number written as the whole of `text` (a leading '+' allowed), or nothing.
std::optional<double> finiteNumber(std::string_view text) {
  if (!text.empty() && text.front() == '+')
    text.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
    return std::nullopt;
  return value;
}

}  // namespace

GeoDatum validatedDatum(GeoDatum datum, const std::string& where) {
  const auto fail = [&](const std::string& what) { throw InputError(where + ": " + what); };
  if (!std::isfinite(datum.latitude))
    fail("latitude " + numberText(datum.latitude) + " is not a number");
  if (!std::isfinite(datum.longitude))
    fail("longitude " + numberText(datum.longitude) + " is not a number");
  if (!std::isfinite(datum.heading))
    fail("heading " + numberText(datum.heading) + " is not a number");
  if (std::abs(datum.latitude) >= kMaxLatitude) {
    fail("latitude " + numberText(datum.latitude) +
         " is outside (-89.9, 89.9) degrees (the poles are not supported)");
  }
  if (std::abs(datum.longitude) > 180.0)
    fail("longitude " + numberText(datum.longitude) + " is outside [-180, 180] degrees");
  datum.heading = wrapPositive(datum.heading, 360.0);
  return datum;
}

GeoDatum parseDatum(std::string_view text, const std::string& option) {
  const std::vector<std::string_view> parts = splitCommas(text);
  if (parts.size() != 2 && parts.size() != 3) {
    throw InputError(option + ": '" + std::string(text) + "' is not LAT,LON[,HEADING] in degrees");
  }
  static constexpr const char* kNames[] = {"latitude", "longitude", "heading"};
  double values[3] = {0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::optional<double> value = finiteNumber(parts[i]);
    if (!value) {
      throw InputError(option + ": " + kNames[i] + " '" + std::string(parts[i]) +
                       "' is not a number (expected LAT,LON[,HEADING] in degrees)");
    }
    values[i] = *value;
  }
  return validatedDatum(GeoDatum{values[0], values[1], values[2]}, option);
}

std::string formatDatum(const GeoDatum& datum) {
  return numberText(datum.latitude) + "," + numberText(datum.longitude) + "," +
         numberText(datum.heading);
}

LocalTangentPlane::LocalTangentPlane(const GeoDatum& datum)
    : m_datum(datum),
      m_cosH(std::cos(radians(datum.heading))),
      m_sinH(std::sin(radians(datum.heading))) {
  const double lat = radians(datum.latitude), lon = radians(datum.longitude);
  const Vec3 origin = surfacePoint(lat, lon);
  const double sLat = std::sin(lat), cLat = std::cos(lat);
  const double sLon = std::sin(lon), cLon = std::cos(lon);
  const double rows[3][3] = {{-sLon, cLon, 0.0},                  // east
                             {-sLat * cLon, -sLat * sLon, cLat},  // north
                             {cLat * cLon, cLat * sLon, sLat}};   // up
  for (int i = 0; i < 3; ++i) {
    m_ecef0[i] = origin[i];
    for (int j = 0; j < 3; ++j)
      m_r[i][j] = rows[i][j];
  }
}

GeoPoint LocalTangentPlane::toGeodetic(Point2 world) const {
  const double east = world.x * m_cosH + world.y * m_sinH;
  const double north = -world.x * m_sinH + world.y * m_cosH;
  Vec3 ecef;
  for (int i = 0; i < 3; ++i)
    ecef[i] = m_ecef0[i] + east * m_r[0][i] + north * m_r[1][i];
  const double longitude = degrees(std::atan2(ecef[1], ecef[0]));
  return {degrees(geodeticLatitude(ecef)), wrapSigned(longitude, 180.0)};
}

Point2 LocalTangentPlane::toMap(const GeoPoint& point) const {
  // The exact inverse of toGeodetic: the plane's point whose ellipsoid normal has this latitude
  // and longitude, i.e. the surface point moved along its normal until it meets the plane. (The
  // orthogonal projection of the surface point, dropping ENU's up, is not the inverse: it is off
  // by about d^3 / (2 R^2), 1.2 cm at 10 km.)
  const double lat = radians(point.latitude), lon = radians(point.longitude);
  const Vec3 surface = surfacePoint(lat, lon);
  const Vec3 normal = surfaceNormal(lat, lon);
  Vec3 offset;  // from the datum, in ECEF
  for (int i = 0; i < 3; ++i)
    offset[i] = surface[i] - m_ecef0[i];
  const double height = -dot(m_r[2], offset) / dot(m_r[2], normal);
  for (int i = 0; i < 3; ++i)
    offset[i] += height * normal[i];
  const double east = dot(m_r[0], offset), north = dot(m_r[1], offset);
  return {east * m_cosH - north * m_sinH, east * m_sinH + north * m_cosH};
}

double LocalTangentPlane::bearingFromMapTheta(double theta) const {
  return wrapPositive(radians(m_datum.heading) + kPi / 2.0 - theta, 2.0 * kPi);
}

double LocalTangentPlane::mapThetaFromBearing(double bearing) const {
  return wrapSigned(radians(m_datum.heading) + kPi / 2.0 - bearing, kPi);
}

}  // namespace bd
