# SPDX-License-Identifier: GPL-3.0-or-later
"""Sample shapes from numpy, shared by the tests."""
import numpy as np
import pytest


def sphere(n, seed=1, radius=1.0):
    p = np.random.default_rng(seed).normal(size=(n, 3))
    return radius * p / np.linalg.norm(p, axis=1)[:, None]


def torus(n, seed=2, major=1.0, minor=0.35):
    """Area-uniform samples (rejection on the tube angle's area element)."""
    rng = np.random.default_rng(seed)
    out = np.empty((0, 3))
    while len(out) < n:
        u, v, w = rng.uniform(0, 2 * np.pi, n), rng.uniform(0, 2 * np.pi, n), rng.uniform(0, 1, n)
        keep = w < (major + minor * np.cos(v)) / (major + minor)
        ring = major + minor * np.cos(v[keep])
        out = np.vstack([out, np.stack([ring * np.cos(u[keep]), ring * np.sin(u[keep]),
                                        minor * np.sin(v[keep])], axis=1)])
    return out[:n]


@pytest.fixture(scope="session")
def sphere_points():
    return sphere(5000)


@pytest.fixture(scope="session")
def torus_points():
    return torus(10000)
