#!/usr/bin/env python3
# Writes a paper map resized (nearest neighbour) to SIZE px on its longer side, as `bulldozer bench
# scaling` resizes it (start and goal scaled to the centre of the pixel they fall in):
#   python3 scripts/scale-map.py maps/map4.yaml SIZE OUT.yaml
import math
import os
import re
import sys

src, size, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
meta = open(src).read()
image = re.search(r"^image:\s*(\S+)", meta, re.M).group(1)
data = open(os.path.join(os.path.dirname(src), image), "rb").read()
# Binary PGM (P5): magic, width, height, maxval, then the pixels.
fields = re.match(rb"P5\s+(?:#[^\n]*\n\s*)*(\d+)\s+(\d+)\s+(\d+)\s", data)
w, h = int(fields.group(1)), int(fields.group(2))
pixels = data[fields.end():]
f = size / max(w, h)
nw, nh = max(1, round(w * f)), max(1, round(h * f))
cols = [min(w - 1, int(c / f)) for c in range(nw)]
rows = bytearray()
for r in range(nh):
    base = min(h - 1, int(r / f)) * w
    src_row = pixels[base:base + w]
    rows += bytes(src_row[c] for c in cols)
name = os.path.splitext(os.path.basename(out))[0]
with open(os.path.join(os.path.dirname(out) or ".", name + ".pgm"), "wb") as fh:
    fh.write(b"P5\n%d %d\n255\n" % (nw, nh))
    fh.write(rows)


def point(key):
    m = re.search(r"^%s:\s*\[([^,]+),\s*([^\]]+)\]" % key, meta, re.M)
    x, y = float(m.group(1)) * f, float(m.group(2)) * f
    return "[%s, %s]" % (math.floor(x) + 0.5, math.floor(y) + 0.5)


res = float(re.search(r"^resolution:\s*(\S+)", meta, re.M).group(1)) / f
with open(out, "w") as fh:
    fh.write("image: %s.pgm\nmode: trinary\nresolution: %.9g\norigin: [0, 0, 0]\nnegate: 0\n"
             "occupied_thresh: 0.65\nfree_thresh: 0.196\nstart: %s\ngoal: %s\n"
             % (name, res, point("start"), point("goal")))
