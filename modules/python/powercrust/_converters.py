# SPDX-License-Identifier: GPL-3.0-or-later
"""Result.to_open3d() and Result.to_trimesh(): the crust, triangulated, in
those packages' mesh types. They are imported only when called, so neither
is needed for anything else."""
import importlib

import numpy as np


def _require(package, install):
    try:
        return importlib.import_module(package)
    except ImportError:
        raise ImportError(f"this needs the '{package}' package, which is not installed "
                          f"(pip install {install})") from None


def to_open3d(result):
    """The crust as an open3d.geometry.TriangleMesh (faces fanned into
    triangles, vertex normals computed)."""
    o3d = _require("open3d", "open3d")
    mesh = o3d.geometry.TriangleMesh(
        o3d.utility.Vector3dVector(np.asarray(result.vertices, dtype=np.float64)),
        o3d.utility.Vector3iVector(np.asarray(result.triangles(), dtype=np.int32)))
    mesh.compute_vertex_normals()
    return mesh


def to_trimesh(result):
    """The crust as a trimesh.Trimesh (faces fanned into triangles; vertices
    kept as they are: process=False)."""
    trimesh = _require("trimesh", "trimesh")
    return trimesh.Trimesh(vertices=np.array(result.vertices),
                           faces=np.asarray(result.triangles(), dtype=np.int64), process=False)
