"""reebcat.contour_tree against the CLI's `contour-tree --json` on the same raw
volume, and extrema counted here from the grid."""

import itertools
import json

import numpy as np

import reebcat
from helpers import cli


def extrema(vol):
    """(minima, maxima) of a generic field on the Freudenthal grid: vertices lower
    (higher) than all of their up to 14 neighbours p +- d, d a non-zero 0/1 vector."""
    nz, ny, nx = vol.shape
    big = np.full((nz + 2, ny + 2, nx + 2), np.inf)
    small = np.full((nz + 2, ny + 2, nx + 2), -np.inf)
    big[1:-1, 1:-1, 1:-1] = vol
    small[1:-1, 1:-1, 1:-1] = vol
    is_min = np.ones(vol.shape, bool)
    is_max = np.ones(vol.shape, bool)
    for d in itertools.product((0, 1), repeat=3):
        if d == (0, 0, 0):
            continue
        for s in (1, -1):
            dz, dy, dx = (s * d[2], s * d[1], s * d[0])
            sl = np.s_[1 + dz : nz + 1 + dz, 1 + dy : ny + 1 + dy, 1 + dx : nx + 1 + dx]
            is_min &= vol < big[sl]
            is_max &= vol > small[sl]
    return int(is_min.sum()), int(is_max.sum())


def test_contour_tree_matches_cli(tmp_path):
    nx, ny, nz = 9, 7, 5
    vol = np.random.default_rng(5).random((nz, ny, nx))
    raw = tmp_path / "field.raw"
    vol.astype("<f8").tofile(raw)
    js = json.loads(cli("contour-tree", "--grid", f"{nx}x{ny}x{nz}", "--dtype", "f64", raw, "--json").stdout)
    ct = reebcat.contour_tree(vol, (nx, ny, nz))
    assert ct.vertices == js["vertices"] == nx * ny * nz
    assert ct.w_diameter == js["w_diameter"]
    assert [(v, x, k) for v, x, k in zip(ct.nodes, ct.values, ct.kinds)] == [
        (n["vertex"], n["value"], n["kind"]) for n in js["nodes"]
    ]
    assert ct.arcs == [(a["from"], a["to"], a["regular"]) for a in js["arcs"]]
    # Independent: extrema counted on the grid, tree shape.
    mins, maxs = extrema(vol)
    assert ct.kinds.count("min") == mins and ct.kinds.count("max") == maxs
    assert len(ct.arcs) == len(ct.nodes) - 1
    assert len(ct.nodes) + sum(a[2] for a in ct.arcs) == ct.vertices
    assert ct.values == sorted(ct.values)
    assert [vol.ravel()[v] for v in ct.nodes] == ct.values
    # A flat array in x-fastest order is the same input.
    flat = reebcat.contour_tree(vol.ravel(), (nx, ny, nz))
    assert (flat.nodes, flat.arcs) == (ct.nodes, ct.arcs)
