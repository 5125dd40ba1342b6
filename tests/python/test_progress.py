# SPDX-License-Identifier: GPL-3.0-or-later
"""Progress reports, cancellation (False, an exception, Ctrl-C) and the GIL."""
import os
import signal
import subprocess
import sys
import textwrap
import threading

import pytest

import powercrust
from conftest import sphere

P = powercrust.Phase


def test_every_phase_starts_and_ends_in_order(sphere_points):
    calls = []
    powercrust.reconstruct(sphere_points, progress=lambda phase, f: calls.append((phase, f)))
    assert all(0.0 <= f <= 1.0 for _, f in calls)
    starts = [phase for phase, f in calls if f == 0.0]
    ends = [phase for phase, f in calls if f == 1.0]
    expected = [P.Preparing, P.Delaunay, P.Poles, P.PowerDiagram, P.Labeling, P.Crust,
                P.PowerShape]
    assert starts == expected and ends == expected


def test_returning_false_cancels(sphere_points):
    seen = []

    def stop_at_delaunay(phase, fraction):
        seen.append(phase)
        return phase != P.Delaunay

    with pytest.raises(powercrust.Cancelled):
        powercrust.reconstruct(sphere_points, progress=stop_at_delaunay)
    assert seen[-1] == P.Delaunay and P.Poles not in seen


class Stop(Exception):
    pass


def test_an_exception_in_the_callback_comes_out_as_itself(sphere_points):
    def fail(phase, fraction):
        if phase == P.PowerDiagram:
            raise Stop("from the callback")

    with pytest.raises(Stop, match="from the callback"):
        powercrust.reconstruct(sphere_points, progress=fail)


def test_keyboard_interrupt_in_the_callback_cancels(sphere_points):
    def interrupt(phase, fraction):
        if phase == P.Poles:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        powercrust.reconstruct(sphere_points, progress=interrupt)
    # The library is left in a usable state: the next run succeeds.
    assert powercrust.reconstruct(sphere_points).genus == 0


def test_cancel_inside_the_noise_handling(sphere_points):
    # CGAL reports from a thread of its own there; the cancel must still
    # come out as an exception in this thread, not end the process.
    with pytest.raises(powercrust.Cancelled):
        powercrust.reconstruct(sphere_points, noise=True,
                               progress=lambda phase, f: not (phase == P.Denoising and f > 0))


def test_ctrl_c_stops_a_run_without_a_callback():
    """SIGINT (Ctrl-C) once the child is inside the library, with progress
    None: the library's next check runs Python's handler and the call raises
    KeyboardInterrupt. The child tells when the Delaunay phase starts."""
    child = textwrap.dedent("""
        import sys, powercrust
        from conftest import sphere
        points = sphere(300000)
        def announce(phase, fraction):
            if phase == powercrust.Phase.Delaunay and fraction == 0.0:
                print("inside", flush=True)
        try:
            powercrust.reconstruct(points, progress=announce)
            print("finished", flush=True)
        except KeyboardInterrupt:
            print("interrupted", flush=True)
    """)
    here = os.path.dirname(__file__)
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([here, os.environ.get("PYTHONPATH", "")]))
    proc = subprocess.Popen([sys.executable, "-c", child], stdout=subprocess.PIPE, text=True,
                            env=env)
    assert proc.stdout.readline().strip() == "inside"
    proc.send_signal(signal.SIGINT)
    rest, _ = proc.communicate(timeout=120)
    assert rest.strip() == "interrupted" and proc.returncode == 0


def test_the_gil_is_released_while_the_library_runs():
    counter = [0]
    done = threading.Event()

    def count():
        while not done.is_set():
            counter[0] += 1

    marks = {}

    def mark(phase, fraction):
        if phase == P.Delaunay:
            marks[fraction] = counter[0]

    worker = threading.Thread(target=count)
    worker.start()
    try:
        powercrust.reconstruct(sphere(50000), progress=mark)
    finally:
        done.set()
        worker.join()
    # Between the Delaunay phase's first and last report only C++ ran in
    # this thread: the counter moved only if the GIL was free.
    assert marks[1.0] - marks[0.0] > 100
