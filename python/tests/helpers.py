"""Shared helpers of the Python tests: the CLI, meshes built in NumPy, file
writers, and independent computations the tests compare against."""

import itertools
import json
import os
import subprocess
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
CLI = Path(os.environ.get("REEBCAT_CLI", ROOT / "target" / "release" / "reebcat"))
CATALOG = ROOT / "catalog" / "v2" / "catalogue.bin"
# The complete published catalogue, the default of the CLI and of Catalog.load()
# (read through its index, which .ci/run builds before the tests).
SPLIT = ROOT / "catalog" / "v2" / "split"


def cli(*args, ok=(0,)):
    """Runs the CLI; returns the completed process (text), checking its exit code."""
    if not CLI.exists():
        raise RuntimeError(f"{CLI} not found: run `cargo build --release` first (or set REEBCAT_CLI)")
    p = subprocess.run([str(CLI), *map(str, args)], capture_output=True, text=True, cwd=ROOT)
    if ok is not None and p.returncode not in ok:
        raise AssertionError(f"reebcat {' '.join(map(str, args))} exited {p.returncode}: {p.stderr}")
    return p


def cli_error(*args):
    """The message of a failing CLI run (stderr without 'error: ')."""
    p = cli(*args, ok=None)
    assert p.returncode == 2, (p.returncode, p.stdout, p.stderr)
    line = p.stderr.strip().splitlines()[-1]
    assert line.startswith("error: "), line
    return line[len("error: "):]


def kuhn_box(nx, ny, nz):
    """The Freudenthal (Kuhn) triangulation of an nx x ny x nz box of cubes, built
    here in NumPy: vertex (i, j, k) has index i + (nx+1)(j + (ny+1)k); each cube is
    cut into the six tetrahedra p, p+e_a, p+e_a+e_b, p+(1,1,1)."""
    sx, sy = nx + 1, ny + 1
    k, j, i = np.meshgrid(np.arange(nz + 1), np.arange(ny + 1), np.arange(nx + 1), indexing="ij")
    points = np.stack([i.ravel(), j.ravel(), k.ravel()], axis=1).astype(float)
    step = np.array([1, sx, sx * sy])
    ci, cj, ck = np.meshgrid(np.arange(nx), np.arange(ny), np.arange(nz), indexing="ij")
    corner = (ci + sx * (cj + sy * ck)).ravel()
    tets = []
    for a, b, _ in itertools.permutations(range(3)):
        tets.append(np.stack([corner, corner + step[a], corner + step[a] + step[b], corner + step.sum()], axis=1))
    return points, np.concatenate(tets).astype(np.int64)


def read_tet(path):
    """Tetrahedra of a .tet file (header 'n_vertices n_tets orientable name'), parsed here."""
    rows = [l.split("#")[0].split() for l in Path(path).read_text().splitlines()]
    rows = [r for r in rows if r]
    n = int(rows[0][0])
    return n, np.array([[int(x) for x in r] for r in rows[1:]], dtype=np.int64)


def write_vtk(path, points, tets, fields):
    """A legacy ASCII VTK unstructured grid with point-data fields (repr keeps floats exact)."""
    out = ["# vtk DataFile Version 3.0", "reebcat test mesh", "ASCII", "DATASET UNSTRUCTURED_GRID"]
    out.append(f"POINTS {len(points)} double")
    out += [" ".join(repr(float(x)) for x in p) for p in points]
    out.append(f"CELLS {len(tets)} {5 * len(tets)}")
    out += ["4 " + " ".join(str(int(v)) for v in t) for t in tets]
    out.append(f"CELL_TYPES {len(tets)}")
    out += ["10"] * len(tets)
    out.append(f"POINT_DATA {len(points)}")
    for name, values in fields.items():
        out += [f"SCALARS {name} double 1", "LOOKUP_TABLE default"]
        out += [repr(float(v)) for v in values]
    Path(path).write_text("\n".join(out) + "\n")


def parse_simplex(name):
    """'vertex 12' -> (12,), 'edge 3-7' -> (3, 7), 'crossing 3-7 x 1-9' -> (3, 7, 1, 9)."""
    kind, rest = name.split(" ", 1)
    return tuple(int(x) for x in rest.replace(" x ", "-").split("-"))


def cli_outcome(o):
    """(outcome, entry, class id, entries) of an outcome in the CLI's JSON (an object
    with a `status`, docs/CATALOG.md "classify --json")."""
    tag = o["status"]
    if tag == "found":
        return tag, o["entry"], None, [o["entry"]]
    if tag == "known_class":
        return tag, None, o["class"], o["entries"]
    if tag in ("new", "missing", "unchecked", "uncatalogued"):
        return tag, None, None, []
    raise AssertionError(f"unknown outcome {o}")


def cli_census(tmp_path, points, tets, f, g, catalog=CATALOG):
    """The CLI's JSON census of the mesh, written as VTK."""
    path = tmp_path / "mesh.vtk"
    write_vtk(path, points, tets, {"f": f, "g": g})
    p = cli("classify", path, "--fields", "f,g", "--catalog", catalog, "--json", ok=(0, 1))
    return json.loads(p.stdout)


def interior_edge_types(tets, f, g):
    """{(a, b): k} for every interior edge a < b, computed here: the link of the
    edge is a cycle; k is half the number of sign changes of the orientation of
    (F(a), F(b), F(c)) along it (0 definite, 1 regular, >= 2 indefinite). Needs a
    map in general position (random floats)."""
    faces = {}
    for t in tets:
        for tri in itertools.combinations(sorted(int(v) for v in t), 3):
            faces[tri] = faces.get(tri, 0) + 1
    boundary_edges = set()
    for tri, n in faces.items():
        if n == 1:
            boundary_edges.update(itertools.combinations(tri, 2))
    link = {}
    for t in tets:
        t = sorted(int(v) for v in t)
        for a, b in itertools.combinations(t, 2):
            c, d = [v for v in t if v not in (a, b)]
            link.setdefault((a, b), []).append((c, d))
    F = np.stack([f, g], axis=1)

    def side(a, b, c):
        u, w = F[b] - F[a], F[c] - F[a]
        return np.sign(u[0] * w[1] - u[1] * w[0])

    types = {}
    for (a, b), pairs in link.items():
        if (a, b) in boundary_edges:
            continue
        changes = sum(side(a, b, c) != side(a, b, d) for c, d in pairs)
        types[(a, b)] = changes // 2
    return types
