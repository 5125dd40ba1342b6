#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Pixel counts of Chromium's PNG screenshots, for the report's browser tests.

  png_stats.py coverage PNG X0 Y0 X1 Y1
      fraction of the pixels in [X0,X1) x [Y0,Y1) that differ from the
      region's top-left pixel (the canvas' clear colour) by more than 24 of 255
  png_stats.py difference PNG_A PNG_B
      fraction of pixels that differ by more than 24 of 255 between two
      pictures of the same size

Decodes 8-bit RGB/RGBA PNGs (the kind Chromium writes) with zlib alone, so
the tests need no imaging library.
"""
import struct
import sys
import zlib


def read_png(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise SystemExit(f"{path}: not a PNG")
    pos, chunks, header = 8, [], None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            chunks.append(body)
        pos += 12 + length
    width, height, depth, colour, _, _, interlace = header
    if depth != 8 or colour not in (2, 6) or interlace:
        raise SystemExit(f"{path}: only 8-bit RGB/RGBA, non-interlaced PNGs are read")
    channels = 3 if colour == 2 else 4
    return width, height, channels, unfilter(zlib.decompress(b"".join(chunks)), width, height, channels)


def paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    return a if pa <= pb and pa <= pc else (b if pb <= pc else c)


def unfilter(raw, width, height, channels):
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        row = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            left = row[i - channels] if i >= channels else 0
            up = previous[i]
            if kind == 1:
                row[i] = (row[i] + left) & 255
            elif kind == 2:
                row[i] = (row[i] + up) & 255
            elif kind == 3:
                row[i] = (row[i] + (left + up) // 2) & 255
            elif kind == 4:
                upleft = previous[i - channels] if i >= channels else 0
                row[i] = (row[i] + paeth(left, up, upleft)) & 255
        rows.append(row)
        previous = row
    return rows


def differs(p, q):
    return max(abs(p[0] - q[0]), abs(p[1] - q[1]), abs(p[2] - q[2])) > 24


def coverage(path, x0, y0, x1, y1):
    width, height, ch, rows = read_png(path)
    x1, y1 = min(x1, width), min(y1, height)
    background = rows[y0][x0 * ch:x0 * ch + 3]
    count = sum(differs(rows[y][x * ch:x * ch + 3], background)
                for y in range(y0, y1, 2) for x in range(x0, x1, 2))
    return count / (((y1 - y0 + 1) // 2) * ((x1 - x0 + 1) // 2))


def difference(path_a, path_b):
    wa, ha, ca, a = read_png(path_a)
    wb, hb, cb, b = read_png(path_b)
    if (wa, ha) != (wb, hb):
        raise SystemExit("pictures of different sizes")
    count = sum(differs(a[y][x * ca:x * ca + 3], b[y][x * cb:x * cb + 3])
                for y in range(0, ha, 2) for x in range(0, wa, 2))
    return count / (((ha + 1) // 2) * ((wa + 1) // 2))


if __name__ == "__main__":
    if len(sys.argv) == 7 and sys.argv[1] == "coverage":
        print(f"{coverage(sys.argv[2], *map(int, sys.argv[3:7])):.4f}")
    elif len(sys.argv) == 4 and sys.argv[1] == "difference":
        print(f"{difference(sys.argv[2], sys.argv[3]):.4f}")
    else:
        raise SystemExit(__doc__)
