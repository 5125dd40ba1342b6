# SPDX-License-Identifier: GPL-3.0-or-later
"""The Python call gives the powercrust app's output, byte for byte, and the
numbers of its summary."""
import os
import re
import subprocess

import numpy as np
import pytest

import powercrust
from conftest import torus

APP = os.environ.get("POWERCRUST_APP")
pytestmark = pytest.mark.skipif(not APP, reason="POWERCRUST_APP (the app's path) not set")


def summary_numbers(stderr):
    crust = re.search(r"crust\s+(\d+) vertices, (\d+) faces", stderr)
    topo = re.search(r"closed 2-manifold (\w+), oriented (\w+), genus (-?\d+), (\d+) component",
                     stderr)
    return (int(crust[1]), int(crust[2]), topo[1] == "yes", topo[2] == "yes", int(topo[3]),
            int(topo[4]))


@pytest.mark.parametrize("app_args, keywords", [
    ([], {}),
    (["--noise", "--holes=3"], {"noise": True, "holes": 3}),
    (["--noise=0"], {"noise": 0}),
    (["--offset", "0.02", "--handles=0"], {"offset": 0.02, "handles": 0}),
])
def test_same_files_and_numbers_as_the_app(tmp_path, app_args, keywords):
    points = torus(8000, seed=5)
    xyz = tmp_path / "torus.xyz"
    np.savetxt(xyz, points, fmt="%.17g")
    app = subprocess.run([APP, str(xyz), "-o", str(tmp_path / "app.ply"), "--mat",
                          str(tmp_path / "app_mat.ply"), *app_args],
                         capture_output=True, text=True)
    assert app.returncode == 0, app.stderr

    r = powercrust.reconstruct(powercrust.read_points(str(xyz)), **keywords)
    r.save(str(tmp_path / "py.ply"))
    r.save_medial_axis(str(tmp_path / "py_mat.ply"))
    assert (tmp_path / "py.ply").read_bytes() == (tmp_path / "app.ply").read_bytes()
    assert (tmp_path / "py_mat.ply").read_bytes() == (tmp_path / "app_mat.ply").read_bytes()
    assert summary_numbers(app.stderr) == (len(r.vertices), len(r.face_offsets) - 1, r.is_closed,
                                           r.is_oriented, r.genus, r.components)
