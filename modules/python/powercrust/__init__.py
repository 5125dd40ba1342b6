# SPDX-License-Identifier: GPL-3.0-or-later
"""The power crust (Amenta, Choi, Kolluri 2001) for Python.

    import numpy as np, powercrust
    points = np.random.default_rng(1).normal(size=(20000, 3))
    points /= np.linalg.norm(points, axis=1)[:, None]
    result = powercrust.reconstruct(points)
    print(result.is_closed, result.genus)       # True 0
    result.save("sphere.ply")

reconstruct() runs the C++ library (modules/core) without the GIL; Ctrl-C
cancels it. read_points() and Result.save() use the apps' file code
(modules/mesh), so a saved solid is byte for byte the powercrust app's.
"""
from ._powercrust import (Cancelled, Error, Options, Phase, Result, __version__,
                          _reconstruct, read_points)
from . import _converters

__all__ = ["reconstruct", "read_points", "Result", "Options", "Phase", "Error", "Cancelled"]

# Defaults of the apps' options whose value may be left out
# (apps/common/options_cli.cpp): --noise, --sharp, --holes, --handles.
_DEFAULT_NOISE_LAMBDA = 0.2
_SHARP_LAMBDA = 0.1
_DEFAULT_HOLE_FACTOR = 4.0
_DEFAULT_HANDLE_FACTOR = 2.0

_FIELDS = frozenset(name for name in dir(Options)
                    if not name.startswith("_") and name not in ("validate",
                                                                 "enable_noise_handling"))


def _number(name, value):
    if isinstance(value, bool):
        raise Error(f"{name} must be a number, got {value!r}")
    try:
        return float(value)
    except (TypeError, ValueError):
        raise Error(f"{name} must be a number, got {value!r}") from None


def _optional_value(name, value, alone):
    """None/False: off (0); True: the app's default; a number: itself."""
    if value is None or value is False:
        return 0.0
    if value is True:
        return alone
    return _number(name, value)


def _set_field(options, name, value):
    if name not in _FIELDS:
        raise Error(f"unknown option '{name}' (options: {', '.join(sorted(_FIELDS))})")
    try:
        setattr(options, name, value)
    except TypeError:
        kind = type(getattr(Options(), name)).__name__
        raise Error(f"{name} must be {'a whole number >= 0' if kind == 'int' else 'a ' + kind}"
                    f", got {value!r}") from None


def _options(noise, sharp, holes, offset, simplify, handles, threads, fields):
    """The app's option logic (apps/common/options_cli.cpp) on keywords."""
    o = Options()
    lam = 0.0
    if isinstance(noise, str):
        if noise != "auto":
            raise Error(f"noise must be 'auto', a number or a bool, got {noise!r}")
    else:  # the caller's choice: no estimate
        lam = _optional_value("noise", noise, _DEFAULT_NOISE_LAMBDA)
        o.noise_auto = False
        if lam > 0:
            o.enable_noise_handling(lam)  # the test plus outliers 4, smoothing 48
    if sharp:
        o.sharp_corners = True
        if lam == 0:
            o.noise_lambda = _SHARP_LAMBDA
    o.hole_factor = _optional_value("holes", holes, _DEFAULT_HOLE_FACTOR)
    o.offset = _number("offset", offset)
    if simplify is not None and simplify is not False:
        eps, delta = (simplify if isinstance(simplify, (tuple, list))
                      else (simplify, None))
        o.simplify_epsilon = _number("simplify", eps)
        o.simplify_delta = o.simplify_epsilon / 4 if delta is None else _number("simplify", delta)
    o.handle_factor = _optional_value("handles", handles, _DEFAULT_HANDLE_FACTOR)
    _set_field(o, "threads", threads)
    for name, value in fields.items():  # explicit fields win
        _set_field(o, name, value)
    o.validate()
    return o


def reconstruct(points, *, normals=None, noise="auto", sharp=False, holes=None, offset=0.0,
                simplify=None, handles=_DEFAULT_HANDLE_FACTOR, threads=0, progress=None,
                **fields):
    """The power crust of surface samples: a closed solid and its medial axis.

    points: any (n, 3) array of numbers; float32 or float64 in C or Fortran
        order is read in place (one copy, into the library's vector).
    normals: None or an (n, 3) array of oriented normals (pointing out of
        the solid), evidence for the labeling when they agree with it
        (normal_use="auto"; "on", "off"); Result.stats["normals_used"] says.
    noise: "auto" (measured from the points: nothing on clean ones, else
        the test, outlier removal and smoothing as the level calls for;
        Result.stats["noise_level"] and the *_used entries say what ran),
        None or False (off), True (lambda 0.2) or lambda: the §6.1 test,
        plus outlier removal (factor 4) and smoothing (48 neighbours), as
        the apps' --noise.
    sharp: §6.2 sharp corners (lambda 0.1 unless noise is given), --sharp.
    holes: None, True (factor 4) or a factor: §7.1 intentional holes.
    offset: §7.2 offset surface at this signed distance (negative inward).
    simplify: None, eps or (eps, delta): §7.3 medial axis simplification
        (delta eps / 4 when not given).
    handles: small handle removal factor (0 or False: off).
    threads: noise-handling threads (0: all cores).
    progress: None or a callable (phase: Phase, fraction: float), called at
        the start (0.0) and end (1.0) of every phase and at most every 50 ms
        in between; returning False cancels (raises Cancelled). Ctrl-C
        cancels too (KeyboardInterrupt); an exception it raises is re-raised.
    **fields: any field of Options by name (box_scale, deep_intersection_cos,
        pole_thinning, noise_lambda, outlier_factor, smoothing_neighbors,
        smoothing_rounds, hole_intersection_cos, simplify_delta,
        settle_labels, min_component_volume, keep_voids, weld_tolerance,
        ...); they override what the keywords above set.

    Returns a Result. Raises Error (a ValueError) with the library's one-line
    message on bad input (NaN, fewer than 4 points, coplanar, wrong shape)
    and on unknown or out-of-range options.
    """
    options = _options(noise, sharp, holes, offset, simplify, handles, threads, fields)
    return _reconstruct(points, normals, options, progress)


Result.to_open3d = _converters.to_open3d
Result.to_trimesh = _converters.to_trimesh
