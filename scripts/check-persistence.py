#!/usr/bin/env python3
"""Cross-check reebcat's merge-tree persistence pairs against gudhi.

For random volumes (continuous f32 values and heavily tied u8 values 0..3) on
Freudenthal grids, compare the 0-dimensional persistence pairs of the sublevel
filtration (reebcat: split tree, elder rule) and the superlevel filtration
(reebcat: join tree) with gudhi's persistence of the lower-star filtration of
the same vertex-edge graph (gudhi.SimplexTree, vertices at f(v), edges at
max(f(u), f(v)); for superlevel sets the same with -f). gudhi's CubicalComplex
is not used: its connectivity is cubical, not Freudenthal.

Pairs of zero persistence depend on tie-breaking and are dropped on both sides;
the remaining multisets of (birth, death) values are filtration invariants.

Usage: check-persistence.py REEBCAT_BINARY [N_CASES]
"""
import json
import os
import subprocess
import sys
import tempfile

import gudhi
import numpy as np

DIRS = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (1, 0, 1), (0, 1, 1), (1, 1, 1)]


def freudenthal_edges(nx, ny, nz):
    idx = np.arange(nx * ny * nz).reshape(nz, ny, nx)  # x fastest
    out = []
    for dx, dy, dz in DIRS:
        a = idx[: nz - dz, : ny - dy, : nx - dx]
        b = idx[dz:, dy:, dx:]
        out.append(np.stack([a.ravel(), b.ravel()], axis=1))
    return np.concatenate(out)


def gudhi_pairs(values, edges):
    st = gudhi.SimplexTree()
    for v, f in enumerate(values):
        st.insert([v], filtration=float(f))
    for a, b in edges:
        st.insert([int(a), int(b)], filtration=float(max(values[a], values[b])))
    st.compute_persistence(persistence_dim_max=True)
    pairs = [
        (float(b), float(d))
        for dim, (b, d) in st.persistence()
        if dim == 0 and d != float("inf") and d > b
    ]
    return sorted(pairs)


def reebcat_pairs(binary, path, dims, dtype):
    spec = "x".join(map(str, dims))
    out = subprocess.run(
        [binary, "contour-tree", path, "--grid", spec, "--dtype", dtype, "--json", "--pairs"],
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    j = json.loads(out)["persistence"]
    sub = sorted((b, d) for b, d in j["sublevel"] if d > b)
    # Superlevel pairs (max, saddle) are sublevel pairs of -f: (-max, -saddle).
    sup = sorted((-b, -d) for b, d in j["superlevel"] if d < b)
    return sub, sup


def main():
    binary = sys.argv[1]
    n_cases = int(sys.argv[2]) if len(sys.argv) > 2 else 24
    rng = np.random.default_rng(20261212)
    failures = 0
    total_pairs = 0
    with tempfile.TemporaryDirectory() as tmp:
        for case in range(n_cases):
            dims = tuple(int(x) for x in rng.integers(2, 11, size=3))
            tied = case % 2 == 1
            n = dims[0] * dims[1] * dims[2]
            if tied:
                values = rng.integers(0, 3, size=n).astype(np.uint8)
                dtype = "u8"
            else:
                values = rng.random(n).astype(np.float32)
                dtype = "f32"
            path = os.path.join(tmp, f"case{case}.raw")
            values.astype("<" + values.dtype.str[1:]).tofile(path)
            f = values.astype(np.float64)
            edges = freudenthal_edges(*dims)
            sub, sup = reebcat_pairs(binary, path, dims, dtype)
            g_sub = gudhi_pairs(f, edges)
            g_sup = gudhi_pairs(-f, edges)
            ok = sub == g_sub and sup == g_sup
            total_pairs += len(sub) + len(sup)
            status = "ok" if ok else "MISMATCH"
            print(f"case {case:2d} {dims} {dtype}: {len(sub)} sublevel, {len(sup)} superlevel pairs: {status}")
            if not ok:
                failures += 1
                print("  reebcat sub", sub[:10], "\n  gudhi   sub", g_sub[:10])
                print("  reebcat sup", sup[:10], "\n  gudhi   sup", g_sup[:10])
    print(f"{n_cases - failures}/{n_cases} cases agree ({total_pairs} pairs compared), gudhi {gudhi.__version__}")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
