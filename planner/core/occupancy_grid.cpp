// SPDX-License-Identifier: MIT
#include "planner/core/occupancy_grid.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace bd {

OccupancyGrid::OccupancyGrid(int width, int height, double resolution, MapOrigin origin)
    : m_cells(width, height, CellState::Free), m_resolution(resolution), m_origin(origin) {}

bool OccupancyGrid::contains(Point2 p) const {
  return p.x >= 0.0 && p.y >= 0.0 && p.x < width() && p.y < height();
}

std::size_t OccupancyGrid::count(CellState s) const {
  return static_cast<std::size_t>(std::count(m_cells.data().begin(), m_cells.data().end(), s));
}

Point2 OccupancyGrid::toWorld(Point2 pixel) const {
  // The image's first row is the map's top; ROS's origin is the lower-left corner, y up.
  // Pixel -> map frame (metres from the lower-left corner, y up) -> world (the origin's pose).
  const Eigen::Vector2d map(pixel.x * m_resolution, (height() - pixel.y) * m_resolution);
  const Eigen::Vector2d world =
      Eigen::Vector2d(m_origin.x, m_origin.y) + Eigen::Rotation2Dd(m_origin.yaw) * map;
  return {world.x(), world.y()};
}

Point2 OccupancyGrid::toPixel(Point2 world) const {
  const Eigen::Vector2d map = Eigen::Rotation2Dd(-m_origin.yaw) *
                              Eigen::Vector2d(world.x - m_origin.x, world.y - m_origin.y);
  return {map.x() / m_resolution, height() - map.y() / m_resolution};
}

}  // namespace bd
