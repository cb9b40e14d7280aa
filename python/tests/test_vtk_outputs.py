"""The VTK files the CLI writes, read with meshio (a reader independent of the
crate's own): `mesh generate --out x.vtu`, `reeb-space --vtu`, and `fiber-surface
--out x.vtk`, checked against what the CLI says of the same run (its JSON, its
summary line, the same mesh written in another format). The census files are in
test_census_vtu.py."""

import collections
import json
import re

import meshio
import numpy as np

from helpers import CATALOG, cli


def col(a):
    return np.asarray(a).ravel()


def appended_zlib(path):
    """Whether a .vtu file is binary appended and zlib compressed, as VTK writes."""
    head = path.read_bytes()[:300]
    return b'compressor="vtkZLibDataCompressor"' in head and b'header_type="UInt64"' in head


def test_a_generated_vtu_is_the_same_mesh_as_its_legacy_vtk(tmp_path):
    args = ("mesh", "generate", "grid", "--dims", "3,3,2", "--map", "float", "--seed", "4", "--out")
    cli(*args, tmp_path / "box.vtu")
    cli(*args, tmp_path / "box.vtk")
    assert appended_zlib(tmp_path / "box.vtu")
    a, b = meshio.read(tmp_path / "box.vtu"), meshio.read(tmp_path / "box.vtk")
    info = json.loads(cli("mesh", "info", tmp_path / "box.vtu", "--json").stdout)["stats"]
    assert len(a.points) == info["vertices"] and [c.type for c in a.cells] == ["tetra"]
    assert len(a.cells[0].data) == info["tetrahedra"] == 6 * 3 * 3 * 2
    assert np.array_equal(a.points, b.points)
    assert np.array_equal(a.cells[0].data, b.cells[0].data)
    for name in ("f", "g"):
        assert np.array_equal(col(a.point_data[name]), col(b.point_data[name])), name


def test_the_reeb_space_vtu_reads_as_its_json_says(tmp_path):
    cli("mesh", "generate", "grid", "--dims", "3,3,2", "--map", "smooth", "--out", tmp_path / "box.vtu")
    cli("reeb-space", tmp_path / "box.vtu", "--fields", "f,g", "--catalog", CATALOG, "-q",
        "--out", tmp_path / "rs.json", "--vtu", tmp_path / "rs.vtu")
    js = json.loads((tmp_path / "rs.json").read_text())
    assert appended_zlib(tmp_path / "rs.vtu")
    m = meshio.read(tmp_path / "rs.vtu")
    data = {k: np.concatenate([col(a) for a in m.cell_data[k]]) for k in m.cell_data}
    types = np.concatenate([[c.type] * len(c.data) for c in m.cells])
    parts = {k.split("=", 1)[1]: int(col(v)[0]) for k, v in m.field_data.items() if k.startswith("Part=")}
    assert parts == {"sheet": 0, "jacobi_arc": 1, "singular_point": 2}
    part = data["Part"]
    # One polygon per face a sheet covers, a line per Jacobi arc, a vertex per point.
    assert set(types[part == 0]) == {"polygon"}
    assert set(types[part == 1]) == {"line"} and set(types[part == 2]) == {"vertex"}
    faces = collections.Counter(data["SheetId"][part == 0].tolist())
    assert faces == {s["id"]: s["faces"] for s in js["sheets"]}
    assert sorted(data["PointId"][part == 2].tolist()) == sorted(p["id"] for p in js["points"])
    assert len(js["points"]) == js["totals"]["points"] > 0
    # Every Jacobi arc is on a curve, each curve has as many arcs as the JSON says,
    # labelled as the JSON labels it (k, or 128 + j for b<j>).
    code = {c["id"]: int(c["label"][1:]) + 128 if c["label"].startswith("b") else int(c["label"]) for c in js["curves"]}
    curves, labels = data["CurveId"][part == 1], data["JacobiLabel"][part == 1]
    assert collections.Counter(curves.tolist()) == {c["id"]: c["arcs"] for c in js["curves"]}
    assert all(code[c] == l for c, l in zip(curves.tolist(), labels.tolist()))
    # Points lie in the plane z = 0 of the range.
    assert np.all(m.points[:, 2] == 0)


def test_a_fiber_surface_vtk_reads_as_its_obj_and_summary_say(tmp_path):
    cli("mesh", "generate", "grid", "--dims", "4,3,3", "--map", "float", "--seed", "2", "--out", tmp_path / "box.vtu")
    runs = {}
    for ext in ("vtk", "obj"):
        p = cli("fiber-surface", tmp_path / "box.vtu", "--fields", "f,g", "--polygon", "0.2,0.2 0.8,0.2 0.8,0.8",
                "--out", tmp_path / f"fs.{ext}")
        runs[ext] = p.stdout + p.stderr
    n_vertices, n_triangles = map(int, re.search(r"(\d+) vertices, (\d+) triangles", runs["vtk"]).groups())
    m = meshio.read(tmp_path / "fs.vtk")
    assert [c.type for c in m.cells] == ["triangle"]
    assert len(m.points) == n_vertices and len(m.cells[0].data) == n_triangles > 0
    # The OBJ, parsed here, is the same surface.
    obj = (tmp_path / "fs.obj").read_text().splitlines()
    verts = np.array([[float(x) for x in l.split()[1:]] for l in obj if l.startswith("v ")])
    tris = np.array([[int(x) - 1 for x in l.split()[1:]] for l in obj if l.startswith("f ")])
    assert np.array_equal(m.points, verts) and np.array_equal(m.cells[0].data, tris)
    # The Euler characteristic the summary states, from the triangles alone.
    edges = {tuple(sorted((t[i], t[(i + 1) % 3]))) for t in tris.tolist() for i in range(3)}
    chi = int(re.search(r"Euler characteristic (-?\d+)", runs["vtk"]).group(1))
    assert len(verts) - len(edges) + len(tris) == chi
