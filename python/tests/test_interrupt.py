"""Ctrl-C stops a long call (issue 27, item 8): a child process running a long
classify, reeb_space or contour_tree (or a read_mesh blocked on a FIFO) gets SIGINT and exits with KeyboardInterrupt
within a few seconds, instead of finishing the computation first (classify of a
random 10³ box ran for about a minute with Ctrl-C ignored)."""

import signal
import subprocess
import sys
import textwrap
import time

import pytest

CHILD = textwrap.dedent(
    """
    import signal
    import sys
    import numpy as np
    import reebcat

    # A runner that starts this suite in the background (`cmd &` without job
    # control) leaves SIGINT ignored, and Python then installs no handler of its
    # own: restore the one an interactive user has.
    signal.signal(signal.SIGINT, signal.default_int_handler)
    what = sys.argv[1]
    rng = np.random.default_rng(1)
    if what == "read_mesh":
        # A FIFO nobody writes: opening it blocks for ever.
        import os, tempfile
        fifo = os.path.join(tempfile.mkdtemp(), "mesh.vtk")
        os.mkfifo(fifo)
        call = lambda: reebcat.read_mesh(fifo)
    elif what == "contour_tree":
        vol = rng.random((160, 160, 160))
        call = lambda: reebcat.contour_tree(vol, (160, 160, 160))
    else:
        n = {"classify": 10, "reeb_space": 5}[what]
        points, tets = reebcat.freudenthal_box(n, n, n)
        f, g = (rng.integers(0, 1000, len(points)).astype(float) for _ in range(2))
        call = lambda: getattr(reebcat, what)(points, tets, f, g)
    print("started", flush=True)
    call()
    print("finished", flush=True)
    """
)


@pytest.mark.skipif(sys.platform == "win32", reason="SIGINT")
@pytest.mark.parametrize("what", ["classify", "reeb_space", "contour_tree", "read_mesh"])
def test_sigint_stops_a_long_call(what):
    p = subprocess.Popen(
        [sys.executable, "-c", CHILD, what], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    )
    try:
        assert p.stdout.readline().strip() == "started"
        time.sleep(1.5)  # well into the computation, which takes tens of seconds
        sent = time.monotonic()
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=60)
        took = time.monotonic() - sent
    finally:
        p.kill()
    assert "finished" not in out, "the call ended before the signal: make it longer"
    assert err.strip().splitlines()[-1] == "KeyboardInterrupt", err
    assert took < 3, f"{what} took {took:.1f} s to stop after SIGINT"
