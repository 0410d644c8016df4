// SPDX-License-Identifier: MIT
#include "planner/bulldozer/map_cache.h"

#include "planner/bulldozer/bulldozer_planner.h"
#include "planner/paths/taut_path.h"

namespace bd {

MapCache::MapCache(std::shared_ptr<const OccupancyGrid> map, double robotRadius,
                   const FieldParameters& field)
    : m_map(std::move(map)),
      m_robotRadius(robotRadius),
      m_field(field),
      m_planningMap(
          std::make_shared<const OccupancyGrid>(inflateForPlanning(*m_map, robotRadius))) {}

bool MapCache::matches(const std::shared_ptr<const OccupancyGrid>& map,
                       const BulldozerSettings& s) const {
  return m_map == map && m_robotRadius == s.robotRadius && m_field.repulsion == s.field.repulsion &&
         m_field.sigmaX == s.field.sigmaX && m_field.sigmaY == s.field.sigmaY &&
         m_field.truncationSigmas == s.field.truncationSigmas;
}

const FreeComponents& MapCache::components() {
  if (!m_components)
    m_components = std::make_unique<FreeComponents>(*m_planningMap);
  return *m_components;
}

const std::shared_ptr<const Grid2D<double>>& MapCache::repulsive() {
  if (!m_repulsive)
    m_repulsive = std::make_shared<const Grid2D<double>>(repulsiveField(*m_map, m_field));
  return m_repulsive;
}

const std::vector<double>& MapCache::repulsiveBlockMeans(int s) {
  const Grid2D<double>& field = *repulsive();
  if (m_repulsiveMeansBlockSize != s) {
    m_repulsiveMeans = blockMeans(field, s);
    m_repulsiveMeansBlockSize = s;
  }
  return m_repulsiveMeans;
}

const BlockGrid& MapCache::blockTopology(int blockSize, Connectivity connectivity, bool* reused) {
  *reused = m_blocks.blockSize() == blockSize && m_blocks.connectivity() == connectivity;
  if (!*reused) {
    m_blocks = makeBlockTopology(*m_planningMap, blockSize, connectivity);
    m_landmarks.reset();
  }
  return m_blocks;
}

const BlockLandmarks& MapCache::blockLandmarks() {
  // 8: the bound is the best of them; more cost a pass each when first asked, fewer bound less.
  if (!m_landmarks)
    m_landmarks = std::make_unique<BlockLandmarks>(m_blocks, 8);
  return *m_landmarks;
}

const ClearanceField& MapCache::clearanceField() {
  if (!m_clearance)
    m_clearance = std::make_unique<ClearanceField>(*m_map);
  return *m_clearance;
}

const ClearanceCost& MapCache::clearanceCost(double wantPx) {
  if (m_cost.wantPx() != wantPx)
    m_cost = ClearanceCost(clearanceField(), wantPx);
  return m_cost;
}

const CornerIndex& MapCache::corners() {
  if (!m_corners)
    m_corners = std::make_unique<CornerIndex>(mapCornerIndex(*m_planningMap));
  return *m_corners;
}

const CornerIndex& MapCache::comfortCorners(double wantPx) {
  if (!m_comfortCorners || m_comfortCornersWantPx != wantPx) {
    m_comfortCorners =
        std::make_unique<CornerIndex>(comfortCornerIndex(*m_planningMap, clearanceCost(wantPx)));
    m_comfortCornersWantPx = wantPx;
  }
  return *m_comfortCorners;
}

const ComfortEdges& MapCache::comfortEdges(double wantPx) {
  if (!m_comfortEdges || m_comfortEdgesWantPx != wantPx ||
      m_comfortEdges->topologyKey() != m_blocks.topologyKey()) {
    m_comfortEdges =
        std::make_unique<ComfortEdges>(m_blocks, *m_planningMap, clearanceCost(wantPx));
    m_comfortEdgesWantPx = wantPx;
  }
  return *m_comfortEdges;
}

}  // namespace bd
