#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Regenerates the seed corpus in corpus/ from datasets/stanford_bunny: small
# cut-down copies of a real scan (a 6 x 5 corner of bun000's range grid) in
# every format the readers take, plus the real bun.conf. Deterministic.
import os
import struct

here = os.path.dirname(os.path.abspath(__file__))
data = os.path.join(here, "..", "..", "datasets", "stanford_bunny", "data")
out = os.path.join(here, "corpus")

# The first vertices of bun000.ply (ascii, after end_header).
with open(os.path.join(data, "bun000.ply")) as f:
    lines = f.read().split("\n")
body = lines[lines.index("end_header") + 1:]
points = [tuple(float(v) for v in body[i].split()[:3]) for i in range(20)]

cols, rows = 6, 5
grid = [i if i < len(points) else -1 for i in range(cols * rows)]  # 20 hits, 10 empty


def header(fmt, with_normals=False, with_grid=True, extra=""):
    h = ["ply", "format %s 1.0" % fmt, "comment cut from bun000.ply",
         "obj_info num_cols %d" % cols, "obj_info num_rows %d" % rows,
         "element vertex %d" % len(points), "property float x", "property float y",
         "property float z"]
    if with_normals:
        h += ["property float nx", "property float ny", "property float nz"]
    h += [extra] if extra else []
    if with_grid:
        h += ["element range_grid %d" % len(grid), "property list uchar int vertex_indices"]
    h += ["end_header"]
    return ("\n".join(h) + "\n").encode()


def write(path, blob):
    with open(os.path.join(out, path), "wb") as f:
        f.write(blob)


# PLY: ascii, binary little and big endian, with the range grid; one with
# normals and an unknown property; one without the grid.
ascii = header("ascii") + "".join("%g %g %g\n" % p for p in points).encode()
ascii += "".join(("1 %d\n" % g) if g >= 0 else "0\n" for g in grid).encode()
write("ply/bun_ascii_grid.ply", ascii)
for fmt, e in (("binary_little_endian", "<"), ("binary_big_endian", ">")):
    blob = header(fmt) + b"".join(struct.pack(e + "3f", *p) for p in points)
    blob += b"".join(struct.pack(e + "Bi", 1, g) if g >= 0 else b"\0" for g in grid)
    write("ply/bun_%s_grid.ply" % fmt.split("_")[1], blob)
normals = header("binary_little_endian", True, False, "property uchar confidence")
normals += b"".join(struct.pack("<6fB", *p, 0, 0, 1, 200) for p in points)
write("ply/normals_le.ply", normals)
faces = header("ascii", False, False).replace(b"end_header", b"element face 1\n"
                                                   b"property list uchar int vertex_indices\nend_header")
faces += "".join("%g %g %g\n" % p for p in points).encode() + b"3 0 1 2\n"
write("ply/ascii_face.ply", faces)

# XYZ: plain, with normals and comments.
write("xyz/bun.xyz", "".join("%g %g %g\n" % p for p in points).encode())
write("xyz/normals.xyz", ("# x y z nx ny nz\n" +
                          "".join("%g %g %g 0 0 1 # n\n" % p for p in points[:8])).encode())

# conf: the real one, and one with a camera line, a comment and a mesh line.
with open(os.path.join(data, "bun.conf"), "rb") as f:
    write("conf/bun.conf", f.read())
write("conf/small.conf", b"# two scans\ncamera 0 0 0 0 0 0 1\nmesh x.ply\n"
      b"bmesh a.ply 0 0 0 0 0 0 1\nbmesh b.ply 1e-3 -2 3.5 0.1 0.2 0.3 0.9\n")
# The poses fuzz_conf found accepted before the fix (an error now).
write("conf/regress_nonfinite_pose.conf", b"bmesh a.ply 1e-3 -2 3.5 0.1 inf 0. 0.9\n"
      b"bmesh b.ply 0 0 0 0 0 0 0\nbmesh c.ply nan 0 0 0 0 0 1\n")
