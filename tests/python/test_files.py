# SPDX-License-Identifier: GPL-3.0-or-later
"""read_points and Result.save through modules/mesh."""
import numpy as np
import pytest

import powercrust


@pytest.fixture(scope="module")
def result(sphere_points):
    return powercrust.reconstruct(sphere_points)


def test_read_points_reads_what_numpy_wrote(tmp_path, sphere_points):
    path = tmp_path / "points.xyz"
    np.savetxt(path, sphere_points, fmt="%.17g", header="a comment")
    points = powercrust.read_points(str(path))
    assert points.shape == sphere_points.shape and np.array_equal(points, sphere_points)


def test_read_points_errors(tmp_path):
    with pytest.raises(powercrust.Error, match="missing.xyz"):
        powercrust.read_points(str(tmp_path / "missing.xyz"))
    bad = tmp_path / "bad.xyz"
    bad.write_text("1 2 3\n4 five 6\n")
    with pytest.raises(powercrust.Error, match=":2"):
        powercrust.read_points(str(bad))


def test_ply_round_trip(tmp_path, result):
    path = tmp_path / "solid.ply"
    result.save(str(path))
    header = path.read_bytes().split(b"end_header")[0].decode()
    assert f"element face {result.stats['crust_faces']}" in header
    for name in ("inner_pole", "outer_radius", "thickness", "lfs"):
        assert name in header
    # The vertices come back as the float coordinates PLY keeps.
    back = powercrust.read_points(str(path))
    assert np.array_equal(back, result.vertices.astype(np.float32).astype(np.float64))


@pytest.mark.parametrize("ext", ["om", "off", "obj", "stl"])
def test_every_format_is_written(tmp_path, result, ext):
    path = tmp_path / f"solid.{ext}"
    result.save(str(path))
    data = path.read_bytes()
    if ext == "off":
        counts = data.split(b"\n")[1].split()
        assert int(counts[0]) == len(result.vertices) and int(counts[1]) == len(result.face_offsets) - 1
    elif ext == "obj":
        assert data.count(b"\nf ") == len(result.face_offsets) - 1
    elif ext == "stl":  # binary: 80-byte header, count, 50 bytes per triangle
        triangles = int.from_bytes(data[80:84], "little")
        assert triangles == len(result.triangles()) and len(data) == 84 + 50 * triangles
    else:
        assert len(data) > 24 * len(result.vertices)
    assert [p.name for p in tmp_path.iterdir()] == [path.name]  # no temporary left


def test_medial_axis_file(tmp_path, result):
    path = tmp_path / "mat.ply"
    result.save_medial_axis(str(path))
    assert f"element vertex {len(result.medial_axis.vertices)}" in path.read_bytes()[:400].decode(
        errors="replace")


def test_save_errors(tmp_path, result):
    with pytest.raises(powercrust.Error, match="cannot write"):
        result.save(str(tmp_path / "no" / "such" / "folder.ply"))
    with pytest.raises(powercrust.Error):
        result.save(str(tmp_path / "solid.xyz"))


def test_converters_say_what_is_missing(result):
    for method, package in ((result.to_trimesh, "trimesh"), (result.to_open3d, "open3d")):
        try:
            __import__(package)
        except ImportError:
            with pytest.raises(ImportError, match=f"'{package}' package"):
                method()
        else:
            mesh = method()
            assert len(mesh.vertices) == len(result.vertices)
