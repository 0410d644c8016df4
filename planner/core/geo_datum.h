// SPDX-License-Identifier: MIT
// Where a map lies on the Earth: a geodetic datum for the map frame, and the local tangent plane
// that converts map metres to WGS-84 latitude / longitude and back.
//
// The datum is the WGS-84 latitude and longitude of the map frame's origin (world (0, 0), not the
// image's corner) and the map's heading: the compass bearing, in degrees clockwise from true north,
// of the map frame's +y axis (0: map y is north and map x is east, as REP 103's ENU frame).
//
// The conversion treats the map as the plane tangent to the WGS-84 ellipsoid at the datum (east,
// north, up at the datum): map metres -> ENU (the heading's rotation) -> ECEF -> geodetic
// latitude / longitude (the point's height above the ellipsoid is dropped: a ground robot). This is
// GeographicLib's LocalCartesian and MAVROS's ENU convention. The one approximation is the plane
// itself: README / PROTOCOL.md give its error over 1 km, and tests/planner/core/geo_datum_test.cpp
// checks it against a geodesic formula written in the test.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "planner/core/geometry.h"

namespace bd {

struct GeoDatum {
  double latitude = 0.0;   // degrees, WGS-84, [-90, 90] (exclusive of the poles: |lat| < 89.9)
  double longitude = 0.0;  // degrees, WGS-84, [-180, 180]
  double heading = 0.0;    // degrees clockwise from true north of the map's +y axis, [0, 360)
  friend bool operator==(const GeoDatum&, const GeoDatum&) = default;
};

struct GeoPoint {
  double latitude = 0.0;   // degrees
  double longitude = 0.0;  // degrees, wrapped into (-180, 180]
  friend bool operator==(const GeoPoint&, const GeoPoint&) = default;
};

// Throws InputError naming the field for a latitude outside (-89.9, 89.9), a longitude outside
// [-180, 180], or a heading that is not finite (the heading is wrapped into [0, 360)).
GeoDatum validatedDatum(GeoDatum datum, const std::string& where);

// "LAT,LON" or "LAT,LON,HEADING" (degrees; the command lines' --datum). Throws InputError with
// `option` in the message ("--datum: 'abc' is not LAT,LON[,HEADING] in degrees").
GeoDatum parseDatum(std::string_view text, const std::string& option);
// "48.1371540,11.5761240,0" (enough digits to round-trip a double through text: the shortest
// such form, so this one is written "48.137154,11.576124,0"); parseDatum reads it back exactly.
std::string formatDatum(const GeoDatum& datum);

class LocalTangentPlane {
 public:
  explicit LocalTangentPlane(const GeoDatum& datum);

  const GeoDatum& datum() const { return m_datum; }
  // Map frame metres -> WGS-84; and back (the inverse projects onto the tangent plane).
  // toMap moves the latitude / longitude's surface point along its ellipsoid normal onto the
  // plane, so it is the exact inverse of toGeodetic (to rounding: 6e-9 m within 10 km); the
  // orthogonal projection (dropping ENU's up) would be off by about d^3 / (2 R^2), 1.2 cm at 10 km.
  GeoPoint toGeodetic(Point2 world) const;
  Point2 toMap(const GeoPoint& point) const;
  // A heading in the map frame (theta, radians counter-clockwise from map +x) <-> a compass
  // bearing (radians clockwise from true north at the datum), and back:
  // bearing = heading + pi/2 - theta, wrapped into [0, 2 pi); theta wrapped into (-pi, pi].
  // True north at the datum, not at the point: the meridian convergence (north turns by about
  // d tan(lat) / R radians over a distance d east or west: 0.009 deg at 1 km and 45 deg) is
  // ignored.
  double bearingFromMapTheta(double theta) const;
  double mapThetaFromBearing(double bearing) const;

 private:
  GeoDatum m_datum;
  double m_ecef0[3];  // the datum in ECEF (m)
  double m_r[3][3];   // rows: east, north, up unit vectors in ECEF
  double m_cosH, m_sinH;
};

}  // namespace bd
