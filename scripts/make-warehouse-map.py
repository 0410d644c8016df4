#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Writes maps/warehouse.png + maps/warehouse.yaml: a large real-world-like SLAM map (issue #13).

A 4000 x 4000 px occupancy map at 0.05 m/px (200 m x 200 m) that looks like what a robot's SLAM
makes of a warehouse with an office wing: an irregular building outline with unknown (never
seen) space outside, rows of shelving racks with cross aisles and pillars, pallets in the open
areas, an office wing of rooms along corridors (doors 30 px = 1.5 m), some rooms unseen (closed
door: unknown inside), walls whose thickness and position wobble along their length, and
speckle noise (false hits) in free space. Everything comes from one seeded random generator:
the same seed writes the same bytes.

The image is an 8-bit grey PNG (ROS map_saver values: 254 free, 0 occupied, 205 unknown),
read through the ROS YAML like the other maps; it compresses to a few hundred KB.
The script checks that start and goal are free and joined (4-connected, on the map shrunk 4x
with a cell free only when its 16 pixels are, so the check is conservative) and prints the size.

Usage: scripts/make-warehouse-map.py [--out maps] [--seed 13]
"""

import argparse
import collections
import os
import random
import sys

from png_writer import GREY, write_png

FREE, OCC, UNKNOWN = 254, 0, 205
W = H = 4000
START = (420.5, 3560.5)   # the loading area, bottom left
GOAL = (3330.5, 400.5)    # an office in the wing, top right


class Grid:
    def __init__(self):
        self.px = bytearray([UNKNOWN]) * (W * H)

    def fill(self, x0, x1, y0, y1, v):
        """Sets every pixel with x0 <= x <= x1, y0 <= y <= y1 (clipped) to v."""
        x0, x1 = max(0, x0), min(W - 1, x1)
        if x0 > x1:
            return
        run = bytes([v]) * (x1 - x0 + 1)
        for y in range(max(0, y0), min(H - 1, y1) + 1):
            self.px[y * W + x0:y * W + x1 + 1] = run

    def get(self, x, y):
        return self.px[y * W + x]


def noisy_wall(g, rng, x0, y0, x1, y1, thick):
    """An axis-aligned wall from (x0, y0) to (x1, y1), drawn in 40 px pieces whose thickness and
    offset wobble by a pixel or two: how a SLAM map shows a straight wall."""
    horizontal = y0 == y1
    length = abs(x1 - x0) if horizontal else abs(y1 - y0)
    a0 = min(x0, x1) if horizontal else min(y0, y1)
    for k in range(0, length + 1, 40):
        t = thick + rng.randint(-1, 1)
        off = rng.randint(-1, 1)
        lo, hi = a0 + k, min(a0 + length, a0 + k + 39)
        if horizontal:
            g.fill(lo, hi, y0 - t // 2 + off, y0 - t // 2 + off + t - 1, OCC)
        else:
            g.fill(x0 - t // 2 + off, x0 - t // 2 + off + t - 1, lo, hi, OCC)


def building(g, rng):
    """The floor inside an L-shaped outline (the top-left corner is outside) and its walls."""
    g.fill(150, 3850, 1250, 3850, FREE)
    g.fill(1450, 3850, 150, 1250, FREE)
    for (x0, y0, x1, y1) in ((150, 1250, 1450, 1250), (1450, 150, 1450, 1250),
                             (1450, 150, 3850, 150), (3850, 150, 3850, 3850),
                             (150, 3850, 3850, 3850), (150, 1250, 150, 3850)):
        noisy_wall(g, rng, x0, y0, x1, y1, 10)


def warehouse(g, rng):
    """Rows of racks 24 px deep with 70 px aisles, broken by cross aisles, pillars on a grid."""
    for x in range(700, 3700, 118):
        for (y0, y1) in ((1500, 2200), (2330, 3000), (3130, 3450)):
            g.fill(x, x + 23, y0, y1, OCC)
            if rng.random() < 0.3:  # a bay left empty: a gap in the rack
                y = rng.randint(y0 + 40, y1 - 120)
                g.fill(x, x + 23, y, y + 80, FREE)
    for x in range(300, 3800, 400):
        for y in range(1400, 3800, 400):
            if g.get(x, y) == FREE:
                g.fill(x - 6, x + 6, y - 6, y + 6, OCC)
    # Pallets in the loading area (left) and along the bottom.
    for _ in range(60):
        x, y = rng.randint(220, 600), rng.randint(1350, 3400)
        s = rng.randint(18, 30)
        g.fill(x, x + s, y, y + s, OCC)
    for _ in range(50):
        x, y = rng.randint(700, 3700), rng.randint(3520, 3780)
        s = rng.randint(18, 30)
        g.fill(x, x + s, y, y + s, OCC)
    # Start and goal areas stay clear.
    g.fill(int(START[0]) - 40, int(START[0]) + 40, int(START[1]) - 40, int(START[1]) + 40, FREE)


def offices(g, rng):
    """The wing above y = 1250: corridors 60 px wide, rooms 300 x 260 with 30 px doors; a wall
    with loading doors separates it from the warehouse."""
    noisy_wall(g, rng, 1450, 1250, 3850, 1250, 8)
    for x in (1800, 2500, 3200):  # wide openings into the warehouse
        g.fill(x, x + 120, 1240, 1262, FREE)
    corridor_y = (560, 1000)
    for cy in corridor_y:
        noisy_wall(g, rng, 1450, cy - 30, 3850, cy - 30, 6)
        noisy_wall(g, rng, 1450, cy + 30, 3850, cy + 30, 6)
    noisy_wall(g, rng, 1700, 150, 1700, 1250, 6)  # a corridor along the wing's west side
    noisy_wall(g, rng, 1760, 150, 1760, 1250, 6)
    bands = ((160, 530), (590, 970), (1030, 1240))
    for bi, (y0, y1) in enumerate(bands):
        for x in range(1760, 3850, 300):
            noisy_wall(g, rng, x, y0, x, y1, 6)
            door_x = x + 120
            if bi != 1:  # doors onto the corridor below or above the band
                y = y1 if bi == 0 else y0
                g.fill(door_x, door_x + 29, y - 8, y + 8, FREE)
            else:
                for y in (y0, y1):
                    g.fill(door_x, door_x + 29, y - 8, y + 8, FREE)
            if bi == 0 and rng.random() < 0.25 and x + 300 < 3850 and not (x <= GOAL[0] < x + 300):
                g.fill(x + 6, x + 294, y0 + 6, y1 - 8, UNKNOWN)  # door closed: never seen inside
                g.fill(door_x, door_x + 29, y1 - 8, y1 + 8, OCC)
            else:
                for _ in range(rng.randint(1, 4)):  # desks
                    dx, dy = rng.randint(x + 30, x + 220), rng.randint(y0 + 40, y1 - 80)
                    if abs(dx - GOAL[0]) > 80 or abs(dy - GOAL[1]) > 80:
                        g.fill(dx, dx + 50, dy, dy + 24, OCC)
    for cy in corridor_y:  # where the corridors cross the west corridor
        g.fill(1690, 1770, cy - 26, cy + 26, FREE)
        g.fill(1706, 1754, cy - 40, cy + 40, FREE)
    for y in (300, 800, 1100):  # doors from the west corridor into the rooms west of it
        g.fill(1690, 1712, y, y + 29, FREE)
    g.fill(1706, 1754, 1240, 1262, FREE)  # the west corridor meets the warehouse


def speckles(g, rng, count):
    """False hits: single occupied pixels and tiny clusters in free space."""
    for _ in range(count):
        x, y = rng.randint(0, W - 2), rng.randint(0, H - 2)
        if g.get(x, y) == FREE:
            s = 0 if rng.random() < 0.8 else 1
            g.fill(x, x + s, y, y + s, OCC)


def connected(g):
    """4-connected BFS on the map shrunk 4x (a cell is free when its 16 pixels are)."""
    f = 4
    w, h = W // f, H // f
    free = bytearray(w * h)
    for cy in range(h):
        rows = [g.px[(cy * f + k) * W:(cy * f + k + 1) * W] for k in range(f)]
        for cx in range(w):
            free[cy * w + cx] = all(r[cx * f:cx * f + f] == b"\xfe" * f for r in rows)
    s = (int(START[0]) // f, int(START[1]) // f)
    t = (int(GOAL[0]) // f, int(GOAL[1]) // f)
    if not free[s[1] * w + s[0]] or not free[t[1] * w + t[0]]:
        return False
    seen = bytearray(w * h)
    seen[s[1] * w + s[0]] = 1
    queue = collections.deque([s])
    while queue:
        x, y = queue.popleft()
        if (x, y) == t:
            return True
        for nx, ny in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
            i = ny * w + nx
            if 0 <= nx < w and 0 <= ny < h and free[i] and not seen[i]:
                seen[i] = 1
                queue.append((nx, ny))
    return False


def write_map_png(path, g):
    return write_png(path, W, H, (g.px[y * W:(y + 1) * W] for y in range(H)), GREY)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    here = os.path.dirname(os.path.abspath(__file__))
    parser.add_argument("--out", default=os.path.join(here, "..", "maps"))
    parser.add_argument("--seed", type=int, default=13)
    args = parser.parse_args()
    rng = random.Random(args.seed)
    g = Grid()
    building(g, rng)
    warehouse(g, rng)
    offices(g, rng)
    speckles(g, rng, 6000)
    ok = connected(g)
    size = write_map_png(os.path.join(args.out, "warehouse.png"), g)
    yaml = (
        "# A 4000x4000 warehouse with an office wing, SLAM-like (noisy walls, speckles, unknown\n"
        "# outside and in unseen rooms); 200 m x 200 m. Generated by scripts/make-warehouse-map.py\n"
        "# --seed %d.\n"
        "image: warehouse.png\nmode: trinary\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\n"
        "# Bulldozer Studio: default start and goal, pixel units (x right, y down, top-left)\n"
        "start: [%g, %g]\ngoal: [%g, %g]\n" % (args.seed, START[0], START[1], GOAL[0], GOAL[1]))
    with open(os.path.join(args.out, "warehouse.yaml"), "w") as f:
        f.write(yaml)
    print("warehouse %dx%d  start %s goal %s  joined %s  png %d bytes"
          % (W, H, START, GOAL, ok, size))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
