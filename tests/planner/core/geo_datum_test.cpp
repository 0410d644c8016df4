// SPDX-License-Identifier: MIT
#include "planner/core/geo_datum.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "planner/core/input_error.h"

namespace bd {
namespace {

constexpr double kPi = std::numbers::pi;

// "8.2e-06": a measured error, for RecordProperty (--gtest_output=xml shows it).
std::string measured(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2g", value);
  return text;
}

double rad(double deg) {
  return deg * kPi / 180.0;
}
double deg(double rad) {
  return rad * 180.0 / kPi;
}

// x wrapped into (-180, 180].
double signedDegrees(double x) {
  x = std::fmod(x, 360.0);
  if (x > 180.0)
    x -= 360.0;
  if (x <= -180.0)
    x += 360.0;
  return x;
}

// WGS-84, written out again here: the checks below must not share the library's constants.
constexpr double kA = 6378137.0;
constexpr double kF = 1.0 / 298.257223563;
constexpr double kB = kA * (1.0 - kF);

struct Geodesic {
  double distance;  // metres along the ellipsoid
  double azimuth;   // initial azimuth at the first point, degrees clockwise from north
};

// Vincenty's inverse formula (Survey Review 23(176), 1975) on WGS-84, independent of the code
// under test (which goes through ECEF instead). Not for nearly antipodal points.
Geodesic vincentyInverse(double lat1, double lon1, double lat2, double lon2) {
  const double u1 = std::atan((1.0 - kF) * std::tan(rad(lat1)));
  const double u2 = std::atan((1.0 - kF) * std::tan(rad(lat2)));
  const double sinU1 = std::sin(u1), cosU1 = std::cos(u1);
  const double sinU2 = std::sin(u2), cosU2 = std::cos(u2);
  const double l = rad(signedDegrees(lon2 - lon1));
  double lambda = l, sinSigma = 0, cosSigma = 1, sigma = 0, cos2Alpha = 1, cos2SigmaM = 0;
  for (int i = 0; i < 200; ++i) {
    const double sinLambda = std::sin(lambda), cosLambda = std::cos(lambda);
    sinSigma = std::hypot(cosU2 * sinLambda, cosU1 * sinU2 - sinU1 * cosU2 * cosLambda);
    if (sinSigma == 0.0)
      return {0.0, 0.0};  // the same point
    cosSigma = sinU1 * sinU2 + cosU1 * cosU2 * cosLambda;
    sigma = std::atan2(sinSigma, cosSigma);
    const double sinAlpha = cosU1 * cosU2 * sinLambda / sinSigma;
    cos2Alpha = 1.0 - sinAlpha * sinAlpha;
    cos2SigmaM = cos2Alpha != 0.0 ? cosSigma - 2.0 * sinU1 * sinU2 / cos2Alpha : 0.0;
    const double c = kF / 16.0 * cos2Alpha * (4.0 + kF * (4.0 - 3.0 * cos2Alpha));
    const double previous = lambda;
    lambda =
        l + (1.0 - c) * kF * sinAlpha *
                (sigma + c * sinSigma *
                             (cos2SigmaM + c * cosSigma * (-1.0 + 2.0 * cos2SigmaM * cos2SigmaM)));
    // Relative: an absolute 1e-14 rad stopped short by 4e-8 m on 1 m lines at the equator.
    if (std::abs(lambda - previous) <= 1e-13 * std::abs(lambda))
      break;
  }
  const double uSq = cos2Alpha * (kA * kA - kB * kB) / (kB * kB);
  const double a = 1.0 + uSq / 16384.0 * (4096.0 + uSq * (-768.0 + uSq * (320.0 - 175.0 * uSq)));
  const double b = uSq / 1024.0 * (256.0 + uSq * (-128.0 + uSq * (74.0 - 47.0 * uSq)));
  const double deltaSigma =
      b * sinSigma *
      (cos2SigmaM + b / 4.0 *
                        (cosSigma * (-1.0 + 2.0 * cos2SigmaM * cos2SigmaM) -
                         b / 6.0 * cos2SigmaM * (-3.0 + 4.0 * sinSigma * sinSigma) *
                             (-3.0 + 4.0 * cos2SigmaM * cos2SigmaM)));
  const double azimuth =
      std::atan2(cosU2 * std::sin(lambda), cosU1 * sinU2 - sinU1 * cosU2 * std::cos(lambda));
  return {kB * a * (sigma - deltaSigma), deg(azimuth)};
}

// The meridian radius of curvature M = a (1 - e^2) / (1 - e^2 sin^2 lat)^(3/2).
double meridianRadius(double latitude) {
  const double e2 = kF * (2.0 - kF);
  const double s = std::sin(rad(latitude));
  return kA * (1.0 - e2) / std::pow(1.0 - e2 * s * s, 1.5);
}

const std::vector<GeoDatum> kDatums = [] {
  std::vector<GeoDatum> datums;
  const GeoDatum places[] = {{0.0, -78.5}, {45.0, 7.7}, {-33.9, 151.2}, {60.0, 24.9}, {78.0, 15.6}};
  for (const GeoDatum& place : places) {
    for (const double heading : {0.0, 37.0, 270.0})
      datums.push_back({place.latitude, place.longitude, heading});
  }
  return datums;
}();
const double kDistances[] = {1.0, 100.0, 1000.0, 10000.0};
constexpr int kDirections = 16;

// Map points at `distance` in kDirections directions (the first along map +x).
std::vector<Point2> ring(double distance) {
  std::vector<Point2> points;
  for (int k = 0; k < kDirections; ++k) {
    const double theta = 2.0 * kPi * k / kDirections;
    points.push_back({distance * std::cos(theta), distance * std::sin(theta)});
  }
  return points;
}

// The plane's errors against the geodesic, the worst over all kDatums and 16 directions
// (measured, Release build, x86-64):
//   distance   |geodesic - |p||   |azimuth - map bearing|
//   1 m        3.0e-09 m          1.8e-07 deg (3e-9 m sideways: rounding)
//   100 m      1.1e-08 m          1.8e-09 deg
//   1 km       8.3e-06 m          1.6e-09 deg (3e-7 m sideways)
//   10 km      8.3e-03 m          1.6e-07 deg (3e-5 m sideways)
// The distance error is the plane's own: the geodesic to a plane point's foot on the ellipsoid is
// d^3 / (3 R^2) shorter than its distance d on the plane (8 um at 1 km, 8 mm at 10 km); the
// azimuth's grows as d^2 (the ellipsoid's normals are skew). The bounds are about 1.5 to 2 times
// the measurement.
struct PlaneBound {
  double distance, distanceError, azimuthError;
};
const PlaneBound kBounds[] = {
    {1.0, 6e-9, 4e-7}, {100.0, 2e-8, 4e-9}, {1000.0, 1.2e-5, 4e-9}, {10000.0, 1.2e-2, 4e-7}};

TEST(GeoDatum, DistanceAndAzimuthAgreeWithVincentyWithinTheMeasuredBounds) {
  for (const PlaneBound& bound : kBounds) {
    double worstDistance = 0.0, worstAzimuth = 0.0;
    for (const GeoDatum& datum : kDatums) {
      const LocalTangentPlane plane(datum);
      for (const Point2 p : ring(bound.distance)) {
        const GeoPoint g = plane.toGeodetic(p);
        const Geodesic geodesic =
            vincentyInverse(datum.latitude, datum.longitude, g.latitude, g.longitude);
        const double bearing = deg(plane.bearingFromMapTheta(std::atan2(p.y, p.x)));
        worstDistance = std::max(worstDistance, std::abs(geodesic.distance - p.norm()));
        worstAzimuth = std::max(worstAzimuth, std::abs(signedDegrees(geodesic.azimuth - bearing)));
      }
    }
    const std::string at = std::to_string(static_cast<int>(bound.distance)) + "m";
    RecordProperty("distance_error_m_at_" + at, measured(worstDistance));
    RecordProperty("azimuth_error_deg_at_" + at, measured(worstAzimuth));
    EXPECT_LE(worstDistance, bound.distanceError) << "at " << bound.distance << " m";
    EXPECT_LE(worstAzimuth, bound.azimuthError) << "at " << bound.distance << " m";
  }
}

// Measured: at most 6.3e-9 m over all kDatums and distances up to 10 km (rounding).
TEST(GeoDatum, ToMapInvertsToGeodeticWithinTenKilometres) {
  double worst = 0.0;
  for (const GeoDatum& datum : kDatums) {
    const LocalTangentPlane plane(datum);
    for (const double d : kDistances) {
      for (const Point2 p : ring(d))
        worst = std::max(worst, distance(plane.toMap(plane.toGeodetic(p)), p));
    }
  }
  RecordProperty("round_trip_error_m", measured(worst));
  EXPECT_LE(worst, 1e-6);
}

TEST(GeoDatum, TheDatumIsTheMapOrigin) {
  for (const GeoDatum& datum : kDatums) {
    const LocalTangentPlane plane(datum);
    const GeoPoint origin = plane.toGeodetic({0.0, 0.0});
    EXPECT_NEAR(origin.latitude, datum.latitude, 1e-12);
    EXPECT_NEAR(origin.longitude, datum.longitude, 1e-12);
    const Point2 back = plane.toMap({datum.latitude, datum.longitude});
    EXPECT_NEAR(back.x, 0.0, 1e-9);
    EXPECT_NEAR(back.y, 0.0, 1e-9);
  }
}

// 1000 m north moves the latitude by 1000 / M radians. Measured, with M taken at the datum: at
// most 0.80 mm off (at 45 deg: M itself changes by 8e-7 of itself over the kilometre); with M
// taken half way, 8.4 um (the plane's own d^3 / (3 R^2)). The longitude does not change.
TEST(GeoDatum, OneKilometreNorthAddsOneKilometreOverTheMeridianRadius) {
  for (const double latitude : {0.0, 45.0, -33.9, 60.0, 78.0}) {
    const LocalTangentPlane plane({latitude, 11.5, 0.0});
    const GeoPoint north = plane.toGeodetic({0.0, 1000.0});
    const double m = meridianRadius(latitude);
    const double atDatum = latitude + deg(1000.0 / m);
    EXPECT_NEAR(rad(north.latitude - atDatum) * m, 0.0, 1.2e-3) << "latitude " << latitude;
    const double halfWay = latitude + deg(1000.0 / meridianRadius((latitude + atDatum) / 2.0));
    EXPECT_NEAR(rad(north.latitude - halfWay) * m, 0.0, 1.2e-5) << "latitude " << latitude;
    EXPECT_NEAR(north.longitude, 11.5, 1e-12) << "latitude " << latitude;
  }
}

// The heading turns the map: at heading h, map +y points along bearing h and map +x along h + 90.
TEST(GeoDatum, TheHeadingIsTheBearingOfMapPlusY) {
  const LocalTangentPlane north({45.0, 7.7, 0.0});
  const LocalTangentPlane east({45.0, 7.7, 90.0});
  const LocalTangentPlane tilted({45.0, 7.7, 37.0});
  const auto near = [](const GeoPoint& a, const GeoPoint& b) {
    return std::abs(a.latitude - b.latitude) < 1e-12 && std::abs(a.longitude - b.longitude) < 1e-12;
  };
  EXPECT_TRUE(near(east.toGeodetic({0.0, 500.0}), north.toGeodetic({500.0, 0.0})));
  EXPECT_TRUE(near(east.toGeodetic({500.0, 0.0}), north.toGeodetic({0.0, -500.0})));
  const Point2 along37{500.0 * std::sin(rad(37.0)),
                       500.0 * std::cos(rad(37.0))};  // x east, y north
  EXPECT_TRUE(near(tilted.toGeodetic({0.0, 500.0}), north.toGeodetic(along37)));
  EXPECT_GT(east.toGeodetic({0.0, 500.0}).longitude, 7.7) << "+y is east at heading 90";
}

TEST(GeoDatum, BearingsAndMapThetasConvertBothWays) {
  const LocalTangentPlane plane({45.0, 7.7, 37.0});
  EXPECT_NEAR(plane.bearingFromMapTheta(kPi / 2.0), rad(37.0), 1e-15) << "map +y";
  EXPECT_NEAR(plane.bearingFromMapTheta(0.0), rad(127.0), 1e-15) << "map +x";
  EXPECT_NEAR(plane.bearingFromMapTheta(kPi), rad(307.0), 1e-14) << "map -x";
  EXPECT_NEAR(plane.bearingFromMapTheta(-kPi / 2.0), rad(217.0), 1e-14) << "map -y";
  for (double theta = -3.1; theta < 3.14; theta += 0.1) {
    const double bearing = plane.bearingFromMapTheta(theta);
    EXPECT_GE(bearing, 0.0);
    EXPECT_LT(bearing, 2.0 * kPi);
    EXPECT_NEAR(plane.mapThetaFromBearing(bearing), theta, 1e-12);
  }
  const LocalTangentPlane west({0.0, 0.0, 270.0});
  EXPECT_NEAR(west.bearingFromMapTheta(kPi / 2.0), rad(270.0), 1e-14);
  EXPECT_NEAR(west.mapThetaFromBearing(0.0), 0.0, 1e-14) << "north is map +x at heading 270";
  EXPECT_NEAR(west.mapThetaFromBearing(rad(90.0)), -kPi / 2.0, 1e-14);
}

TEST(GeoDatum, LongitudeIsWrappedAcrossTheAntimeridian) {
  const LocalTangentPlane date({10.0, 179.99, 0.0});
  const GeoPoint east = date.toGeodetic({5000.0, 0.0});
  EXPECT_LT(east.longitude, -179.9);
  EXPECT_GT(east.longitude, -180.0);
  EXPECT_LT(distance(date.toMap(east), {5000.0, 0.0}), 1e-6);
  for (const double longitude : {180.0, -180.0}) {
    const GeoPoint origin = LocalTangentPlane({0.0, longitude, 0.0}).toGeodetic({0.0, 0.0});
    EXPECT_EQ(origin.longitude, 180.0) << "(-180, 180]: " << longitude;
  }
}

// MAVLink's MISSION_ITEM_INT carries latitude and longitude as degrees x 1e7. Rounding both to
// 1e-7 deg moves a point by at most sqrt(2) x 0.5e-7 deg x 111.3 km/deg = 7.9 mm (at the equator,
// less where the degree of longitude is shorter). Measured over all kDatums and distances: 7.4 mm.
TEST(GeoDatum, DegE7QuantisationMovesAPointByUnderOnePointTwoCentimetres) {
  const auto quantised = [](double degrees) { return std::round(degrees * 1e7) / 1e7; };
  double worst = 0.0;
  for (const GeoDatum& datum : kDatums) {
    const LocalTangentPlane plane(datum);
    for (const double d : kDistances) {
      for (const Point2 p : ring(d)) {
        const GeoPoint g = plane.toGeodetic(p);
        const Point2 back = plane.toMap({quantised(g.latitude), quantised(g.longitude)});
        worst = std::max(worst, distance(back, p));
      }
    }
  }
  RecordProperty("degE7_error_m", measured(worst));
  EXPECT_LE(worst, 0.012);
}

TEST(GeoDatum, ParseDatumReadsTwoOrThreeNumbers) {
  EXPECT_EQ(parseDatum("48.1,11.5", "--datum"), (GeoDatum{48.1, 11.5, 0.0}));
  EXPECT_EQ(parseDatum("48.1,11.5,90", "--datum"), (GeoDatum{48.1, 11.5, 90.0}));
  EXPECT_EQ(parseDatum(" -33.9 , 151.2 ", "--datum"), (GeoDatum{-33.9, 151.2, 0.0}));
  EXPECT_EQ(parseDatum("+1,-180,-90", "--datum"), (GeoDatum{1.0, -180.0, 270.0}));
  EXPECT_EQ(parseDatum("0,180,360", "--datum"), (GeoDatum{0.0, 180.0, 0.0})) << "heading wrapped";
}

TEST(GeoDatum, FormatDatumRoundTripsThroughParseDatum) {
  const GeoDatum datums[] = {{48.137154, 11.576124, 0.0},
                             {-33.86785192837465, 151.20732, 359.99999999},
                             {0.1 + 0.2, -179.9999999, 1e-300}};
  for (const GeoDatum& d : datums)
    EXPECT_EQ(parseDatum(formatDatum(d), "x"), d) << formatDatum(d);
  EXPECT_EQ(formatDatum({48.137154, 11.576124, 0.0}), "48.137154,11.576124,0");
}

std::string parseError(const std::string& text) {
  try {
    parseDatum(text, "--datum");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error for '" + text + "'";
}

TEST(GeoDatum, ParseDatumRefusesBadTextWithOneLineNamingTheOption) {
  EXPECT_EQ(parseError("abc"), "--datum: 'abc' is not LAT,LON[,HEADING] in degrees");
  EXPECT_EQ(parseError("48.1,abc"),
            "--datum: longitude 'abc' is not a number (expected LAT,LON[,HEADING] in degrees)");
  EXPECT_EQ(parseError("91,0"),
            "--datum: latitude 91 is outside (-89.9, 89.9) degrees (the poles are not supported)");
  EXPECT_EQ(
      parseError("89.9,0"),
      "--datum: latitude 89.9 is outside (-89.9, 89.9) degrees (the poles are not supported)");
  EXPECT_EQ(parseError("0,181"), "--datum: longitude 181 is outside [-180, 180] degrees");
  EXPECT_EQ(parseError("nan,11.5"),
            "--datum: latitude 'nan' is not a number (expected LAT,LON[,HEADING] in degrees)");
  EXPECT_EQ(parseError("48.1,11.5,inf"),
            "--datum: heading 'inf' is not a number (expected LAT,LON[,HEADING] in degrees)");
  EXPECT_EQ(parseError("1,2,3,4"), "--datum: '1,2,3,4' is not LAT,LON[,HEADING] in degrees");
  EXPECT_EQ(parseError(""), "--datum: '' is not LAT,LON[,HEADING] in degrees");
  EXPECT_EQ(parseError("48.1,"),
            "--datum: longitude '' is not a number (expected LAT,LON[,HEADING] in degrees)");
}

TEST(GeoDatum, ValidatedDatumNamesTheFieldAndWrapsTheHeading) {
  const auto error = [](GeoDatum d) {
    try {
      validatedDatum(d, "map.yaml: line 4: datum");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error({-90.0, 0.0, 0.0}),
            "map.yaml: line 4: datum: latitude -90 is outside (-89.9, 89.9) degrees (the poles are "
            "not supported)");
  EXPECT_EQ(error({0.0, -180.5, 0.0}),
            "map.yaml: line 4: datum: longitude -180.5 is outside [-180, 180] degrees");
  EXPECT_EQ(error({0.0, 0.0, std::nan("")}),
            "map.yaml: line 4: datum: heading nan is not a number");
  EXPECT_EQ(validatedDatum({1.0, 2.0, -450.0}, "x"), (GeoDatum{1.0, 2.0, 270.0}));
  EXPECT_EQ(validatedDatum({1.0, 2.0, 720.5}, "x"), (GeoDatum{1.0, 2.0, 0.5}));
}

}  // namespace
}  // namespace bd
