# SPDX-License-Identifier: MIT
"""The one PNG writer of the map scripts (make-paper-maps.py, make-warehouse-map.py): 8-bit rows,
no filter, zlib level 9, so the same pixels always give the same bytes."""

import struct
import zlib

GREY, RGB = 0, 2  # PNG colour types


def write_png(path, width, height, rows, colour_type):
    """Writes `rows` (height byte rows, each width pixels of the colour type) to `path`; returns
    the file's size."""
    raw = b"".join(b"\x00" + bytes(row) for row in rows)

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(
            ">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    png = b"\x89PNG\r\n\x1a\n" + chunk(
        b"IHDR", struct.pack(">IIBBBBB", width, height, 8, colour_type, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)
    return len(png)
