// SPDX-License-Identifier: MIT
// An occupancy grid with a resolution (metres per pixel) and an origin, as ROS map_server has it.
#pragma once

#include <cstdint>
#include <optional>

#include "planner/core/geo_datum.h"
#include "planner/core/geometry.h"
#include "planner/core/grid2d.h"

namespace bd {

enum class CellState : std::uint8_t { Free = 0, Occupied = 1, Unknown = 2 };

// The pose of the lower-left pixel's lower-left corner in the world frame (ROS `origin`).
struct MapOrigin {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
  friend bool operator==(const MapOrigin&, const MapOrigin&) = default;
};

class OccupancyGrid {
 public:
  OccupancyGrid() = default;
  OccupancyGrid(int width, int height, double resolution = 0.05, MapOrigin origin = {});

  int width() const { return m_cells.width(); }
  int height() const { return m_cells.height(); }
  double resolution() const { return m_resolution; }
  const MapOrigin& origin() const { return m_origin; }
  void setResolution(double metresPerPixel) { m_resolution = metresPerPixel; }
  void setOrigin(MapOrigin origin) { m_origin = origin; }
  // Where the world frame lies on the Earth (planner/core/geo_datum.h), when the map says.
  const std::optional<GeoDatum>& datum() const { return m_datum; }
  void setDatum(std::optional<GeoDatum> datum) { m_datum = datum; }

  bool inBounds(int col, int row) const { return m_cells.inBounds(col, row); }
  bool inBounds(Cell c) const { return m_cells.inBounds(c); }
  // True when p lies inside [0, width) x [0, height).
  bool contains(Point2 p) const;

  CellState state(int col, int row) const { return m_cells(col, row); }
  CellState state(Cell c) const { return m_cells(c); }
  void setState(int col, int row, CellState s) { m_cells(col, row) = s; }
  void setState(Cell c, CellState s) { m_cells(c) = s; }

  // Planning reads only these: unknown counts as blocked. Outside the map is blocked.
  bool isFree(int col, int row) const {
    return inBounds(col, row) && m_cells(col, row) == CellState::Free;
  }
  bool isFree(Cell c) const { return isFree(c.col, c.row); }
  bool isFree(Point2 p) const { return contains(p) && isFree(cellOf(p)); }

  const Grid2D<CellState>& cells() const { return m_cells; }
  Grid2D<CellState>& cells() { return m_cells; }
  std::size_t count(CellState s) const;

  // Pixel frame (x right, y down, from the top-left corner) <-> world frame (metres, ROS).
  Point2 toWorld(Point2 pixel) const;
  Point2 toPixel(Point2 world) const;

  friend bool operator==(const OccupancyGrid&, const OccupancyGrid&) = default;

 private:
  Grid2D<CellState> m_cells;
  double m_resolution = 0.05;
  MapOrigin m_origin;
  std::optional<GeoDatum> m_datum;
};

}  // namespace bd
