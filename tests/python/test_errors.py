# SPDX-License-Identifier: GPL-3.0-or-later
"""Bad input and bad options raise powercrust.Error with one line."""
import numpy as np
import pytest

import powercrust


def raises(points, **kw):
    with pytest.raises(powercrust.Error) as info:
        powercrust.reconstruct(points, **kw)
    message = str(info.value)
    assert message and "\n" not in message
    return message


def test_nan_names_the_point(sphere_points):
    p = sphere_points.copy()
    p[17, 1] = np.nan
    assert raises(p) == "point 17 has a NaN or infinite coordinate"


def test_three_points():
    assert "at least 4 distinct points" in raises(np.eye(3))


def test_coplanar_points():
    p = np.random.default_rng(0).uniform(size=(100, 3))
    p[:, 2] = 0
    assert "lie on one plane" in raises(p)


@pytest.mark.parametrize("bad", [np.zeros((10, 2)), np.zeros(30), np.zeros((2, 5, 3)),
                                 "points", [[1, 2], [3, 4]]])
def test_wrong_shape_or_type(bad):
    assert "points must be an (n, 3) array" in raises(bad)


def test_unknown_keyword(sphere_points):
    assert "unknown option 'colour'" in raises(sphere_points, colour=1)


def test_out_of_range_value_gives_the_library_message(sphere_points):
    assert raises(sphere_points, box_scale=0.5) == "box_scale must be a finite number > 1, got 0.500000"
    assert "smoothing needs 6 to 1000" in raises(sphere_points, smoothing_neighbors=3)


def test_wrong_value_types(sphere_points):
    assert "noise must be 'auto', a number or a bool" in raises(sphere_points, noise="high")
    assert "noise must be a number" in raises(sphere_points, noise=[1])
    assert "threads must be a whole number" in raises(sphere_points, threads=-1)
    assert "progress must be a callable" in raises(sphere_points, progress=3)


def test_error_is_a_value_error():
    assert issubclass(powercrust.Error, ValueError)
    assert issubclass(powercrust.Cancelled, powercrust.Error)
