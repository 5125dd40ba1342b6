#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Notebook-style example: the bundled Stanford bunny scans to a watertight
solid with the powercrust Python package. Run from the repository root
after scripts/build.sh:

    PYTHONPATH=build/python /usr/bin/python3 examples/python/bunny_solid.py [OUT.ply]

Each `# %%` block is one notebook cell (Jupyter, VS Code and Spyder run
them one by one). The scans are placed with the poses of bun.conf only; the
scan2solid app also refines the alignment (ICP) and merges on a grid tied
to the measured spacing, so its solid is cleaner than this one."""
# %% The scans and their poses (bun.conf: bmesh FILE tx ty tz qx qy qz qw).
import sys
import time
from pathlib import Path

import numpy as np

import powercrust

data = Path("datasets/stanford_bunny/data")
out = Path(sys.argv[1] if len(sys.argv) > 1 else "out/bunny_python.ply")


def rotation(qx, qy, qz, qw):
    """The rotation matrix of a unit quaternion."""
    return np.array([
        [1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qz * qw), 2 * (qx * qz + qy * qw)],
        [2 * (qx * qy + qz * qw), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - qx * qw)],
        [2 * (qx * qz - qy * qw), 2 * (qy * qz + qx * qw), 1 - 2 * (qx * qx + qy * qy)]])


scans = []
for line in (data / "bun.conf").read_text().splitlines():
    words = line.split()
    if not words or words[0] != "bmesh":
        continue
    t, q = np.array(words[2:5], float), np.array(words[5:9], float)
    points = powercrust.read_points(str(data / words[1]))
    # p_world = R(q)^T p + t (the convention scan2solid reads bun.conf with),
    # row-wise: p @ R.
    scans.append(points @ rotation(*q) + t)
    print(f"{words[1]:14s} {len(points):7d} points")

# %% One point per 1 mm cell: overlapping scans must not stack samples that
# are almost on top of each other (they would make tiny, noisy cells).
merged = np.vstack(scans)
cells = np.floor(merged / 0.001).astype(np.int64)
_, first = np.unique(cells, axis=0, return_index=True)
samples = merged[np.sort(first)]
print(f"{len(merged)} points -> {len(samples)} samples")

# %% The power crust, with the noise handling for scanner noise and
# misalignment; progress on one line.
def show(phase, fraction):
    if fraction in (0.0, 1.0):
        print(f"{phase.name:14s} {'started' if fraction == 0 else 'done'}", flush=True)


start = time.perf_counter()
result = powercrust.reconstruct(samples, noise=True, progress=show)
print(f"{time.perf_counter() - start:.1f} s: {result}")
print("closed", result.is_closed, "oriented", result.is_oriented, "genus", result.genus)

# %% Per-vertex thickness (distance to the medial axis) and the solid on disk.
print(f"thickness: median {np.median(result.thickness) * 1000:.1f} mm, "
      f"max {result.thickness.max() * 1000:.1f} mm")
out.parent.mkdir(parents=True, exist_ok=True)
result.save(str(out))
result.save_medial_axis(str(out.with_name(out.stem + "_mat.ply")))
print("wrote", out, "and", out.with_name(out.stem + "_mat.ply"))
