// SPDX-License-Identifier: MIT
// Block values, parts, passability and connectivity.
//
// Parts (Free connectivity): the free pixels of a block joined by 8-connected steps without corner
// cutting that stay inside the block. A diagonal step without corner cutting has both side pixels
// free, and inside a block those lie in the block too, so the parts are the 4-connected components
// of the block's free pixels.
//
// Connections (Free): parts P and Q of two 8-neighbouring blocks are connected when one legal step
// (8-connected, no corner cutting) goes from a pixel of P to a pixel of Q. A path from P to Q
// inside P u Q must make such a step, and the step is such a path by itself. Only two kinds of step
// need looking at: an orthogonal step across a block border, and a diagonal step through the corner
// point where four blocks meet (its two side pixels lie in the two other blocks; they must be free
// in the map, the robot passes the corner point). Any other diagonal step across a border has one
// side pixel in each of its two blocks, and the orthogonal step through that pixel joins the same
// two parts. One pass over the pixels finds every connection; the test compares it with a flood
// fill in the union of the two parts.
#include "planner/blocks/block_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "planner/core/input_error.h"

namespace bd {
namespace {

// BlockGrid::component(): the components of the graph of passable nodes, labelled 1, 2, ... in
// order of their least node id, by one depth-first search each; 0 for an impassable node.
std::vector<int> passableComponents(const std::vector<char>& passable,
                                    const std::vector<int>& adjacency,
                                    const std::vector<int>& adjacencyStart) {
  const int n = int(passable.size());
  std::vector<int> label(n, 0), stack;
  int next = 0;
  for (int first = 0; first < n; ++first) {
    if (!passable[first] || label[first] != 0)
      continue;
    label[first] = ++next;
    stack.push_back(first);
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      for (int k = adjacencyStart[c]; k < adjacencyStart[c + 1]; ++k) {
        const int m = adjacency[k] - 1;
        if (passable[m] && label[m] == 0) {
          label[m] = next;
          stack.push_back(m);
        }
      }
    }
  }
  return label;
}

}  // namespace

std::vector<double> blockMeans(const Grid2D<double>& field, int blockSize) {
  if (blockSize < 1)
    throw InputError("block size must be >= 1 pixel, got " + std::to_string(blockSize));
  const int w = field.width(), h = field.height();
  const int cols = (w + blockSize - 1) / blockSize, rows = (h + blockSize - 1) / blockSize;
  std::vector<double> sums(static_cast<std::size_t>(rows) * cols, 0.0);
  for (int r = 0; r < h; ++r) {  // row by row: cache friendly
    const int br = r / blockSize;
    for (int c = 0; c < w; ++c)
      sums[br * cols + c / blockSize] += field(c, r);
  }
  for (int br = 0; br < rows; ++br)
    for (int bc = 0; bc < cols; ++bc) {
      const double bw = std::min((bc + 1) * blockSize, w) - bc * blockSize;
      const double bh = std::min((br + 1) * blockSize, h) - br * blockSize;
      sums[br * cols + bc] /= bw * bh;
    }
  return sums;
}

int BlockGrid::blockAt(Point2 pixel) const {
  if (!m_topology || !(pixel.x >= 0.0 && pixel.y >= 0.0 && pixel.x < m_topology->width &&
                       pixel.y < m_topology->height))
    return 0;
  const int c = static_cast<int>(std::floor(pixel.x)) / m_topology->blockSize;
  const int r = static_cast<int>(std::floor(pixel.y)) / m_topology->blockSize;
  return id(r, c);
}

int BlockGrid::nodeAtCell(int x, int y) const {
  const Topology& t = *m_topology;
  if (!t.pixelNode.empty()) {
    const int n = t.pixelNode[static_cast<std::size_t>(y) * t.width + x];
    if (n != 0)
      return n;
  }
  return id(y / t.blockSize, x / t.blockSize);
}

int BlockGrid::nodeAt(Point2 pixel) const {
  const int block = blockAt(pixel);
  if (block == 0)
    return 0;
  return nodeAtCell(static_cast<int>(std::floor(pixel.x)), static_cast<int>(std::floor(pixel.y)));
}

std::vector<int> BlockGrid::partsOf(int block) const {
  std::vector<int> out{block};
  for (int n = count() + 1; n <= nodeCount(); ++n)
    if (m_topology->nodeBlock[n - 1] == block)
      out.push_back(n);
  return out;
}

BlockGrid::Rect BlockGrid::rect(int id) const {
  const int b = blockOf(id);
  const int r = (b - 1) / cols(), c = (b - 1) % cols(), s = blockSize();
  return {c * s, r * s, std::min((c + 1) * s, m_topology->width),
          std::min((r + 1) * s, m_topology->height)};
}

bool BlockGrid::connected(int a, int b) const {
  const auto& n = neighbours(a);
  return std::binary_search(n.begin(), n.end(), b);
}

BlockGrid BlockGrid::withValues(const Grid2D<double>& field) const {
  if (!m_topology)
    throw InputError("blocks: no block grid to value");
  const Topology& t = *m_topology;
  if (field.width() != t.width || field.height() != t.height)
    throw InputError("field is " + std::to_string(field.width()) + "x" +
                     std::to_string(field.height()) + " but the blocks cover " +
                     std::to_string(t.width) + "x" + std::to_string(t.height));
  return withBlockValues(blockMeans(field, t.blockSize));
}

BlockGrid BlockGrid::withBlockValues(const std::vector<double>& perBlock) const {
  if (!m_topology)
    throw InputError("blocks: no block grid to value");
  const Topology& t = *m_topology;
  if (perBlock.size() != static_cast<std::size_t>(count()))
    throw InputError("blocks: " + std::to_string(perBlock.size()) + " values for " +
                     std::to_string(count()) + " blocks");
  BlockGrid g;
  g.m_topology = m_topology;
  g.m_values.resize(t.nodeBlock.size());
  for (std::size_t n = 0; n < t.nodeBlock.size(); ++n)
    g.m_values[n] = perBlock[t.nodeBlock[n] - 1];
  return g;
}

BlockGrid makeBlocks(const Grid2D<double>& field, const OccupancyGrid& map, int blockSize,
                     Connectivity connectivity) {
  if (blockSize < 1)
    throw InputError("block size must be >= 1 pixel, got " + std::to_string(blockSize));
  if (field.width() != map.width() || field.height() != map.height())
    throw InputError("field is " + std::to_string(field.width()) + "x" +
                     std::to_string(field.height()) + " but the map is " +
                     std::to_string(map.width()) + "x" + std::to_string(map.height()));
  return makeBlockTopology(map, blockSize, connectivity).withValues(field);
}

BlockGrid makeBlockTopology(const OccupancyGrid& map, int blockSize, Connectivity connectivity) {
  if (blockSize < 1)
    throw InputError("block size must be >= 1 pixel, got " + std::to_string(blockSize));
  auto t = std::make_shared<BlockGrid::Topology>();
  t->blockSize = blockSize;
  t->width = map.width();
  t->height = map.height();
  t->cols = (t->width + blockSize - 1) / blockSize;
  t->rows = (t->height + blockSize - 1) / blockSize;
  t->connectivity = connectivity;
  const int w = t->width, h = t->height, cols = t->cols, n = t->rows * t->cols;
  auto blockOfCell = [&](int x, int y) { return (y / blockSize) * cols + x / blockSize + 1; };
  auto free = [&](int x, int y) { return map.state(x, y) == CellState::Free; };

  t->nodeBlock.resize(n);
  for (int id = 1; id <= n; ++id)
    t->nodeBlock[id - 1] = id;
  t->passable.assign(n, 0);
  // Sums of the free pixels' centres per node, for the node centres.
  std::vector<double> sumX(n, 0.0), sumY(n, 0.0);
  std::vector<long> pixels(n, 0);
  auto addPixel = [&](int node, int x, int y, int sign) {
    sumX[node - 1] += sign * (x + 0.5);
    sumY[node - 1] += sign * (y + 0.5);
    pixels[node - 1] += sign;
  };

  if (connectivity == Connectivity::Geometric) {
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (free(x, y)) {
          t->passable[blockOfCell(x, y) - 1] = 1;
          addPixel(blockOfCell(x, y), x, y, 1);
        }
    t->neighbours.assign(n, {});
    for (int id = 1; id <= n; ++id) {
      const int r = (id - 1) / cols, c = (id - 1) % cols;
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
          const int rr = r + dr, cc = c + dc;
          if ((dr || dc) && rr >= 0 && cc >= 0 && rr < t->rows && cc < cols)
            t->neighbours[id - 1].push_back(rr * cols + cc + 1);  // loop order: ascending
        }
    }
  } else {
    // Parts: a 4-connected flood inside each block that is neither all free nor all blocked, on a
    // byte mask. pixelNode records only the pixels of further parts (0 elsewhere: the block's own
    // id), so a map without cut blocks writes nothing. This runs once per map.
    std::vector<std::uint8_t> open(static_cast<std::size_t>(w) * h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        open[static_cast<std::size_t>(y) * w + x] = free(x, y) ? 1 : 0;
    std::vector<int>& label = t->pixelNode;
    std::vector<int> local, stack;
    for (int id = 1; id <= n; ++id) {
      const int x0 = ((id - 1) % cols) * blockSize, y0 = ((id - 1) / cols) * blockSize;
      const int x1 = std::min(x0 + blockSize, w), y1 = std::min(y0 + blockSize, h);
      const int bw = x1 - x0, area = bw * (y1 - y0);
      int freeCount = 0;
      long long twiceX = 0, twiceY = 0;  // sums of 2x + 1 and 2y + 1: the pixel centres, doubled
      for (int y = y0; y < y1; ++y) {
        const std::uint8_t* row = &open[static_cast<std::size_t>(y) * w];
        int inRow = 0;
        for (int x = x0; x < x1; ++x)
          if (row[x]) {
            ++inRow;
            twiceX += 2 * x + 1;
          }
        freeCount += inRow;
        twiceY += static_cast<long long>(inRow) * (2 * y + 1);
      }
      sumX[id - 1] = twiceX * 0.5;
      sumY[id - 1] = twiceY * 0.5;
      pixels[id - 1] = freeCount;
      if (freeCount == 0)
        continue;
      t->passable[id - 1] = 1;
      if (freeCount == area)
        continue;             // one part, the whole block
      local.assign(area, 0);  // part index + 1 of every free pixel of the block
      int parts = 0;
      for (int i0 = 0; i0 < area; ++i0) {
        const int sx = x0 + i0 % bw, sy = y0 + i0 / bw;
        if (!open[static_cast<std::size_t>(sy) * w + sx] || local[i0] != 0)
          continue;
        ++parts;
        local[i0] = parts;
        stack.assign(1, i0);
        while (!stack.empty()) {
          const int i = stack.back();
          stack.pop_back();
          const int lx = i % bw, ly = i / bw;
          auto visit = [&](int j, int x, int y) {
            if (local[j] == 0 && open[static_cast<std::size_t>(y) * w + x]) {
              local[j] = parts;
              stack.push_back(j);
            }
          };
          if (lx > 0)
            visit(i - 1, x0 + lx - 1, y0 + ly);
          if (x0 + lx + 1 < x1)
            visit(i + 1, x0 + lx + 1, y0 + ly);
          if (ly > 0)
            visit(i - bw, x0 + lx, y0 + ly - 1);
          if (y0 + ly + 1 < y1)
            visit(i + bw, x0 + lx, y0 + ly + 1);
        }
      }
      if (parts == 1)
        continue;
      if (label.empty())
        label.assign(static_cast<std::size_t>(w) * h, 0);
      const int firstExtra = int(t->nodeBlock.size()) + 1;  // node of part 2
      for (int k = 2; k <= parts; ++k) {
        t->nodeBlock.push_back(id);
        t->passable.push_back(1);
        sumX.push_back(0.0);
        sumY.push_back(0.0);
        pixels.push_back(0);
      }
      for (int i = 0; i < area; ++i)
        if (local[i] >= 2) {
          const int x = x0 + i % bw, y = y0 + i / bw, node = firstExtra + local[i] - 2;
          label[static_cast<std::size_t>(y) * w + x] = node;
          addPixel(id, x, y, -1);  // the block's sums keep its first part only
          addPixel(node, x, y, 1);
        }
    }
    // Connections: orthogonal steps across block borders and diagonal steps through corners,
    // block pair by block pair (right, down, and the two lower corners of every block), so each
    // pair of parts is found once per pair of blocks and no global sort is needed.
    t->neighbours.assign(t->nodeBlock.size(), {});
    auto at = [&](int x, int y) { return static_cast<std::size_t>(y) * w + x; };
    std::vector<std::pair<int, int>> pairs;
    auto nodeOf = [&](std::size_t i, int block) {
      return label.empty() || label[i] == 0 ? block : label[i];
    };
    auto add = [&](std::size_t i, int blockI, std::size_t j, int blockJ) {
      const std::pair<int, int> p{nodeOf(i, blockI), nodeOf(j, blockJ)};
      if (pairs.empty() || pairs.back() != p)  // pixels along a border mostly repeat the pair
        pairs.push_back(p);
    };
    auto flush = [&]() {
      std::sort(pairs.begin(), pairs.end());
      pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
      for (const auto& [a, b] : pairs) {
        t->neighbours[a - 1].push_back(b);
        t->neighbours[b - 1].push_back(a);
      }
      pairs.clear();
    };
    auto allOpen = [&](int x, int y) {  // the 2 x 2 pixels with top-left (x, y)
      return open[at(x, y)] && open[at(x + 1, y)] && open[at(x, y + 1)] && open[at(x + 1, y + 1)];
    };
    for (int id = 1; id <= n; ++id) {
      const int x0 = ((id - 1) % cols) * blockSize, y0 = ((id - 1) / cols) * blockSize;
      const int x1 = std::min(x0 + blockSize, w), y1 = std::min(y0 + blockSize, h);
      if (x1 < w) {
        for (int y = y0; y < y1; ++y)
          if (open[at(x1 - 1, y)] && open[at(x1, y)])
            add(at(x1 - 1, y), id, at(x1, y), id + 1);
        flush();
      }
      if (y1 < h) {
        for (int x = x0; x < x1; ++x)
          if (open[at(x, y1 - 1)] && open[at(x, y1)])
            add(at(x, y1 - 1), id, at(x, y1), id + cols);
        flush();
        if (x1 < w && allOpen(x1 - 1, y1 - 1)) {
          add(at(x1 - 1, y1 - 1), id, at(x1, y1), id + cols + 1);
          flush();
        }
        if (x0 > 0 && allOpen(x0 - 1, y1 - 1)) {
          add(at(x0, y1 - 1), id, at(x0 - 1, y1), id + cols - 1);
          flush();
        }
      }
    }
    for (auto& list : t->neighbours)
      std::sort(list.begin(), list.end());
  }

  // Node centres: the mean of the free pixels' centres, else the block's centre.
  t->centres.resize(t->nodeBlock.size());
  for (std::size_t n = 0; n < t->nodeBlock.size(); ++n) {
    if (pixels[n] > 0) {
      t->centres[n] = {sumX[n] / double(pixels[n]), sumY[n] / double(pixels[n])};
    } else {
      const int b = t->nodeBlock[n], c = (b - 1) % cols, r = (b - 1) / cols;
      t->centres[n] = {(c * blockSize + std::min((c + 1) * blockSize, w)) / 2.0,
                       (r * blockSize + std::min((r + 1) * blockSize, h)) / 2.0};
    }
  }

  t->adjacencyStart.reserve(t->neighbours.size() + 1);
  t->adjacencyStart.push_back(0);
  for (const auto& list : t->neighbours) {
    t->adjacency.insert(t->adjacency.end(), list.begin(), list.end());
    t->adjacencyStart.push_back(static_cast<int>(t->adjacency.size()));
  }
  t->component = passableComponents(t->passable, t->adjacency, t->adjacencyStart);

  BlockGrid g;
  g.m_values.assign(t->nodeBlock.size(), 0.0);
  g.m_topology = std::move(t);
  return g;
}

}  // namespace bd
