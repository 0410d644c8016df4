#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Regenerates the maps in maps/ (a developer tool; the build and CI do not need it).

The paper's four experimental maps, re-created at 100x100 px from its descriptions ("Experimental
Results" and the caption of the block-wise analysis figure), plus a few extra maps. Each map is
written as a ROS map_server pair NAME.yaml + NAME.pgm (trinary, resolution 0.05 m/px, origin
[0, 0, 0]) with Bulldozer Studio's extra keys `start: [x, y]` and `goal: [x, y]` (pixel units:
x right, y down, from the image's top-left corner; pixel (c, r) covers [c, c+1) x [r, r+1)) and,
on the maps whose passages only a point robot passes, `robot: point`.

Obstacles are axis-aligned rectangles given as inclusive pixel ranges (x0, x1, y0, y1) and discs.
The script checks that start and goal are free and joined by an 8-connected free path without
corner cutting (so every map is solvable) and that every gap is at least 4 px wide.

Usage: scripts/make-paper-maps.py [--out maps] [--render DIR]
  --render DIR also writes DIR/NAME.png, scaled up, with the block grid (s = 10), start (red) and
  goal (green), for looking at the maps.
"""

import argparse
import collections
import os
import sys

from png_writer import RGB, write_png

FREE, OCC = 254, 0


class Map:
    def __init__(self, name, width, height, start, goal, comment):
        self.name, self.width, self.height = name, width, height
        self.start, self.goal, self.comment = start, goal, comment
        self.datum = None  # (latitude, longitude, heading) as text, or None
        self.robot = None  # the robot the map is made for ("point" or a profile's name), or None
        self.pixels = bytearray([FREE]) * (width * height)

    def rect(self, x0, x1, y0, y1):
        """Blocks every pixel with x0 <= x <= x1 and y0 <= y <= y1 (clipped to the map)."""
        for y in range(max(0, y0), min(self.height - 1, y1) + 1):
            for x in range(max(0, x0), min(self.width - 1, x1) + 1):
                self.pixels[y * self.width + x] = OCC

    def disc(self, cx, cy, r):
        """Blocks every pixel whose centre lies within r of (cx, cy)."""
        for y in range(self.height):
            for x in range(self.width):
                if (x + 0.5 - cx) ** 2 + (y + 0.5 - cy) ** 2 <= r * r:
                    self.pixels[y * self.width + x] = OCC

    def free(self, x, y):
        return 0 <= x < self.width and 0 <= y < self.height and self.pixels[y * self.width + x] == FREE


def connected(m):
    """8-connected BFS from start to goal; a diagonal step needs both side cells free."""
    s = (int(m.start[0]), int(m.start[1]))
    g = (int(m.goal[0]), int(m.goal[1]))
    if not m.free(*s) or not m.free(*g):
        return False
    seen = {s}
    queue = collections.deque([s])
    while queue:
        x, y = queue.popleft()
        if (x, y) == g:
            return True
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                if dx == 0 and dy == 0:
                    continue
                n = (x + dx, y + dy)
                if n in seen or not m.free(*n):
                    continue
                if dx and dy and not (m.free(x + dx, y) and m.free(x, y + dy)):
                    continue
                seen.add(n)
                queue.append(n)
    return False


def narrowest_gap(m):
    """The smallest run of free pixels between two obstacle pixels along a row or a column."""
    best = None
    for horizontal in (True, False):
        outer = m.height if horizontal else m.width
        inner = m.width if horizontal else m.height
        for a in range(outer):
            run, seen_obstacle = 0, False
            for b in range(inner):
                x, y = (b, a) if horizontal else (a, b)
                if m.free(x, y):
                    run += 1
                else:
                    if seen_obstacle and run > 0:
                        best = run if best is None else min(best, run)
                    seen_obstacle, run = True, 0
    return best


def map1():
    m = Map("map1", 100, 100, (8.5, 8.5), (91.5, 91.5),
            "Paper map 1: a simple environment with a few convex obstacles off the direct line; "
            "no local-minimum trap.")
    m.disc(34, 62, 7)
    m.disc(64, 32, 7)
    m.rect(72, 84, 60, 65)
    m.rect(24, 30, 26, 32)
    return m


def map2():
    m = Map("map2", 100, 100, (10.5, 10.5), (88.5, 88.5),
            "Paper map 2: an obstacle arrangement with one trap on the way: an L-shaped corner "
            "opening towards the start across the direct line, plus clutter.")
    # The trap: a horizontal bar and a vertical bar meeting at (62, 58), concave towards the start.
    m.rect(30, 64, 56, 59)
    m.rect(61, 64, 28, 59)
    # Clutter that leaves the way around the trap open.
    m.rect(14, 34, 74, 77)
    m.disc(82, 22, 7)
    m.rect(78, 90, 70, 74)
    return m


def map3():
    m = Map("map3", 100, 100, (50.5, 6.5), (20.5, 90.5),
            "Paper map 3: maze-like, several traps and narrow passages (gaps of 6 px): a wall "
            "under the start with its gap far to the left, a cup between the walls, a second wall "
            "whose gap is far to the right, and a third wall above the goal whose gap is behind.")
    m.rect(0, 12, 28, 31)     # wall 1, gap x 13-18
    m.rect(19, 99, 28, 31)
    m.rect(58, 60, 38, 47)    # a cup opening upwards between walls 1 and 2
    m.rect(76, 78, 38, 47)
    m.rect(58, 78, 45, 47)
    m.rect(0, 80, 55, 58)     # wall 2, gap x 81-86
    m.rect(87, 99, 55, 58)
    m.rect(30, 33, 38, 55)    # a divider standing on wall 2 (a pocket on its right)
    m.rect(0, 70, 75, 78)     # wall 3, gap x 71-76, the goal below its left end
    m.rect(77, 99, 75, 78)
    m.rect(44, 47, 78, 92)    # a stub below wall 3
    m.robot = "point"         # the gaps are 0.3 m: the Pioneer 3-DX (0.5 m wide) cannot pass
    return m


def map4():
    m = Map("map4", 100, 100, (45.5, 8.5), (45.5, 85.5),
            "Paper map 4: the classic U-shaped obstacle in front of the goal. With block size "
            "s = 10 the goal lies in block 85 (x 40-49, y 80-89) and the U's cavity around "
            "block 55 (x 40-49, y 50-59) opens upwards, towards the start.")
    m.rect(30, 33, 25, 65)    # left arm
    m.rect(60, 63, 25, 65)    # right arm
    m.rect(30, 63, 60, 65)    # bottom wall across blocks 64-66
    m.datum = ("47.397742", "8.545594", "0")
    return m


def narrow_gap():
    m = Map("narrow_gap", 100, 100, (50.5, 10.5), (50.5, 90.5),
            "A wall across the map with one 4 px gap, away from the direct line: a trap in front "
            "of the wall and a narrow passage.")
    m.rect(0, 19, 48, 52)
    m.rect(24, 99, 48, 52)    # gap x 20-23
    m.robot = "point"         # a 0.2 m gap
    return m


def nested_u():
    m = Map("nested_u", 100, 100, (50.5, 6.5), (50.5, 92.5),
            "Two nested U-shapes opening towards the start with the goal behind both: the inner "
            "cup is a trap inside the outer one.")
    m.rect(15, 18, 20, 78)    # outer U
    m.rect(81, 84, 20, 78)
    m.rect(15, 84, 75, 78)
    m.rect(35, 38, 35, 60)    # inner U
    m.rect(61, 64, 35, 60)
    m.rect(35, 64, 57, 60)
    return m


def office():
    m = Map("office", 400, 400, (30.5, 30.5), (370.5, 370.5),
            "A 400x400 office: outer walls, two corridors, rooms with 12 px doors.")
    t = 3  # wall thickness
    m.rect(0, 399, 0, t - 1)
    m.rect(0, 399, 400 - t, 399)
    m.rect(0, t - 1, 0, 399)
    m.rect(400 - t, 399, 0, 399)
    # A horizontal corridor y 180-219 and a vertical corridor x 180-219.
    for y in (178, 220):
        m.rect(0, 179, y, y + t - 1)
        m.rect(220, 399, y, y + t - 1)
    for x in (178, 220):
        m.rect(x, x + t - 1, 0, 179)
        m.rect(x, x + t - 1, 220, 399)
    # Room dividers in each quadrant.
    m.rect(0, 179, 88, 88 + t - 1)
    m.rect(220, 399, 88, 88 + t - 1)
    m.rect(0, 179, 310, 310 + t - 1)
    m.rect(220, 399, 310, 310 + t - 1)
    m.rect(88, 88 + t - 1, 0, 88)
    m.rect(310, 310 + t - 1, 310, 399)
    # Doors (12 px) into the corridors and between rooms: clear them again.
    def door(x0, x1, y0, y1):
        for y in range(y0, y1 + 1):
            for x in range(x0, x1 + 1):
                m.pixels[y * m.width + x] = FREE
    door(40, 51, 178, 180)     # top-left rooms -> corridor
    door(130, 141, 88, 90)     # between the top-left rooms
    door(88, 90, 40, 51)       # out of the start's room
    door(178, 180, 130, 141)   # top-left -> vertical corridor
    door(260, 271, 178, 180)   # top-right -> corridor
    door(220, 222, 40, 51)     # top-right -> vertical corridor
    door(300, 311, 88, 90)
    door(60, 71, 220, 222)     # bottom-left -> corridor
    door(120, 131, 310, 312)
    door(340, 351, 220, 222)   # bottom-right -> corridor
    door(220, 222, 260, 271)
    door(350, 361, 310, 312)   # into the goal's room
    door(310, 312, 340, 351)
    # Furniture.
    m.rect(30, 60, 120, 140)
    m.rect(250, 290, 120, 135)
    m.rect(260, 275, 250, 290)
    m.disc(100, 260, 12)
    return m


def write_ros(m, out):
    pgm = b"P5\n%d %d\n255\n" % (m.width, m.height) + bytes(m.pixels)
    with open(os.path.join(out, m.name + ".pgm"), "wb") as f:
        f.write(pgm)
    yaml = (
        "# %s\n# Generated by scripts/make-paper-maps.py.\n"
        "image: %s.pgm\nmode: trinary\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\n"
        "# Bulldozer Studio: default start and goal, pixel units (x right, y down, top-left)\n"
        "start: [%g, %g]\ngoal: [%g, %g]\n"
        % (m.comment, m.name, m.start[0], m.start[1], m.goal[0], m.goal[1]))
    if m.robot:
        yaml += ("# Bulldozer Studio: the robot the map is made for (point or a robot profile)\n"
                 "robot: %s\n" % m.robot)
    if m.datum:
        yaml += ("# Where the map lies on the Earth (latitude, longitude of the world origin; heading "
                 "of +y from\n# north): PX4 SITL's default home, so that ArduPilot or PX4 vehicles "
                 "take its global waypoints.\ndatum: [%s, %s, %s]\n" % m.datum)
    with open(os.path.join(out, m.name + ".yaml"), "w") as f:
        f.write(yaml)


def render(m, out):
    scale = 6 if m.width <= 100 else 2
    rows = []
    for Y in range(m.height * scale):
        row = bytearray()
        y = Y // scale
        for X in range(m.width * scale):
            x = X // scale
            v = 255 if m.free(x, y) else 40
            colour = [v, v, v]
            if m.width <= 100 and (x % 10 == 0 and X % scale == 0 or y % 10 == 0 and Y % scale == 0):
                colour = [150, 170, 230] if v == 255 else [60, 60, 120]
            for (px, py), c in ((m.start, (220, 30, 30)), (m.goal, (30, 170, 30))):
                if (X / scale - px) ** 2 + (Y / scale - py) ** 2 <= (2.0 if m.width <= 100 else 5.0) ** 2:
                    colour = list(c)
            row += bytes(colour)
        rows.append(row)
    write_png(os.path.join(out, m.name + ".png"), m.width * scale, m.height * scale, rows, RGB)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    here = os.path.dirname(os.path.abspath(__file__))
    parser.add_argument("--out", default=os.path.join(here, "..", "maps"))
    parser.add_argument("--render", metavar="DIR")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    ok = True
    for make in (map1, map2, map3, map4, narrow_gap, nested_u, office):
        m = make()
        gap = narrowest_gap(m)
        solvable = connected(m)
        print("%-11s %dx%d  start %s goal %s  solvable %s  narrowest gap %s px"
              % (m.name, m.width, m.height, m.start, m.goal, solvable, gap))
        if not solvable or (gap is not None and gap < 4):
            ok = False
        write_ros(m, args.out)
        if args.render:
            os.makedirs(args.render, exist_ok=True)
            render(m, args.render)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
