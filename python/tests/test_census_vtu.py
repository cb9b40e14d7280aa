"""`reebcat classify MESH --out census.vtu` read with meshio (an independent VTU
reader), against the CLI's `classify --json` census of the same mesh and against
the mesh built here: points, tetrahedra, the map, boundary vertices computed here,
class ids as SHA-256 of the signature text, Jacobi edges and crossings."""

import hashlib
import itertools
import json

import meshio
import numpy as np

from helpers import CATALOG, cli, kuhn_box, write_vtk


def col(a):
    """A one-component array (meshio keeps the component axis: shape (n, 1))."""
    return np.asarray(a).ravel()


def names(mesh, array):
    """The names of the codes of `array`: the field-data annotations
    `<array>=<name>`, each holding its code (0, 1, … once each)."""
    coded = {int(col(v)[0]): k.split("=", 1)[1] for k, v in mesh.field_data.items() if k.startswith(array + "=")}
    assert sorted(coded) == list(range(len(coded))), coded
    return [coded[c] for c in range(len(coded))]


def decode(mesh, name, codes):
    table = names(mesh, name)
    return [table[c] if c >= 0 else None for c in col(codes)]


def class_id(signature):
    return "S-" + hashlib.sha256(signature.encode()).hexdigest()[:16] if signature else None


def expected(kind, i, it):
    o = it["outcome"]
    # Whatever meets the boundary is classed by its marked signature.
    return (kind, i, o["status"], it["jacobi_type"], o.get("entry"), class_id(it.get("boundary_signature") or it["signature"]))


def boundary_vertices(tets):
    count = {}
    for t in tets:
        for tri in itertools.combinations(sorted(int(v) for v in t), 3):
            count[tri] = count.get(tri, 0) + 1
    return {v for tri, n in count.items() if n == 1 for v in tri}


def rows(mesh, data):
    cols = [decode(mesh, n, data[n]) for n in ("kind", "outcome", "jacobi_type", "entry", "class")]
    items = col(data["item"])
    return [(cols[0][i], int(items[i]), cols[1][i], cols[2][i], cols[3][i], cols[4][i]) for i in range(len(items))]


def test_census_vtu_reads_with_meshio_as_the_json_says(tmp_path):
    points, tets = kuhn_box(4, 3, 3)
    rng = np.random.default_rng(11)
    f, g = rng.random(len(points)), rng.random(len(points))
    path = tmp_path / "mesh.vtk"
    write_vtk(path, points, tets, {"f": f, "g": g})
    out = tmp_path / "census.vtu"
    p = cli("classify", path, "--fields", "f,g", "--catalog", CATALOG, "--json", "--out", out, ok=(0, 1))
    js = json.loads(p.stdout)
    assert f"wrote {tmp_path / 'census.jacobi.vtu'}" in p.stderr
    items = js["items"]

    # The mesh: points, tetrahedra and the map exactly as given.
    m = meshio.read(out)
    assert np.array_equal(m.points, points)
    assert [c.type for c in m.cells] == ["tetra"]
    assert {tuple(sorted(t)) for t in m.cells[0].data.tolist()} == {tuple(sorted(t)) for t in tets.tolist()}
    assert np.array_equal(col(m.point_data["f"]), f) and np.array_equal(col(m.point_data["g"]), g)
    boundary = boundary_vertices(tets)
    want = [("boundary" if v in boundary else "interior", -1, None, None, None, None) for v in range(len(points))]
    for i, it in enumerate(items):
        # Every vertex kind is a vertex item: interior, reaching the boundary, or of it.
        if it["kind"] in ("vertex", "vertex_boundary", "boundary_vertex"):
            want[it["simplex"][0]] = expected("vertex", i, it)
    assert rows(m, m.point_data) == want
    assert any(w[0] == "vertex" for w in want)

    # The Jacobi file: a line per edge item, two vertex cells per crossing item.
    j = meshio.read(tmp_path / "census.jacobi.vtu")
    blocks = {c.type: (k, c.data) for k, c in enumerate(j.cells)}
    edges = [(i, it) for i, it in enumerate(items) if it["kind"] in ("edge", "edge_boundary", "boundary_edge")]
    crossings = [(i, it) for i, it in enumerate(items) if it["kind"] in ("crossing", "crossing_boundary", "boundary_crossing")]
    assert edges and crossings
    assert [c.type for c in j.cells] == ["line", "vertex"]
    vertex = col(j.point_data["vertex"])
    k, lines = blocks["line"]
    assert [[int(vertex[p]) for p in line] for line in lines] == [it["simplex"] for _, it in edges]
    data = {name: j.cell_data[name][k] for name in j.cell_data}
    assert rows(j, data) == [expected("edge", i, it) for i, it in edges]
    assert col(data["k"]).tolist() == [it["params"][0] for _, it in edges]
    for line in lines:
        for p in line:
            assert np.array_equal(j.points[p], points[vertex[p]])
    k, verts = blocks["vertex"]
    assert len(verts) == 2 * len(crossings)
    data = {name: j.cell_data[name][k] for name in j.cell_data}
    assert rows(j, data) == [expected("crossing", i, it) for i, it in crossings for _ in range(2)]
    ks, ms = col(data["k"]), col(data["m"])
    for x, (_, it) in enumerate(crossings):
        a, b, c, d = it["simplex"]
        for side, (u, w) in enumerate([(a, b), (c, d)]):
            p = verts[2 * x + side][0]
            assert vertex[p] == -1
            lo, hi = np.minimum(points[u], points[w]), np.maximum(points[u], points[w])
            assert np.all(lo <= j.points[p]) and np.all(j.points[p] <= hi)
            assert [ks[2 * x + side], ms[2 * x + side]] == it["params"]

    # Tables: the census's distinct strings, sorted, the same in both files.
    for name, values in [
        ("entry", {it["outcome"].get("entry") for it in items} - {None}),
        ("class", {class_id(it.get("boundary_signature") or it["signature"]) for it in items} - {None}),
        ("jacobi_type", {it["jacobi_type"] for it in items}),
    ]:
        assert names(m, name) == names(j, name) == sorted(values)
    assert names(m, "outcome") == ["found", "known_class", "new", "missing", "unchecked", "uncatalogued"]
    assert names(m, "kind") == ["interior", "vertex", "boundary"] and names(j, "kind") == ["edge", "crossing"]
    # Written as VTK writes by default: binary appended, zlib compressed.
    for path in (out, tmp_path / "census.jacobi.vtu"):
        head = path.read_bytes()[:400]
        assert b'compressor="vtkZLibDataCompressor"' in head and b'header_type="UInt64"' in head
