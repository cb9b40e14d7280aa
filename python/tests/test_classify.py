"""reebcat.classify against the CLI's `classify --json` on the same mesh, and
against edge types computed here from the arrays."""

import numpy as np
import pytest

import reebcat
from helpers import ROOT, cli_census, cli_outcome, interior_edge_types, kuhn_box, parse_simplex, read_tet


def records_as_cli(census):
    return [
        {
            "kind": r.kind,
            "simplex": list(r.simplex),
            "params": r.params,
            "jacobi_type": r.jacobi_type,
            "signature": r.signature or None,
            "boundary_signature": r.boundary_signature,
            "outcome": (r.outcome, r.entry, r.class_id if r.outcome == "known_class" else None, r.entries),
        }
        for r in census.records
    ]


def cli_records(js):
    keys = ("kind", "simplex", "params", "jacobi_type", "signature", "boundary_signature", "outcome")
    return [dict({k: it[k] for k in keys}, outcome=cli_outcome(it["outcome"])) for it in js["items"]]


def check_against_cli(tmp_path, points, tets, f, g, catalog):
    census = reebcat.classify(points, tets, f, g, catalog=catalog)
    js = cli_census(tmp_path, points, tets, f, g)
    assert records_as_cli(census) == cli_records(js)
    totals = js["totals"]
    assert census.boundary_simplices == totals["boundary_simplices"]
    assert census.uncatalogued == totals["uncatalogued"]
    assert census.separated_crossings == totals["separated_crossings"]
    assert len(census.records) == totals["items"]
    for r in census.records:
        assert r.simplex == parse_simplex(r.name)
        if r.outcome == "found":
            assert r.class_id == catalog.entry(r.entry).class_id
    return census


def check_edges(census, tets, f, g):
    """The interior edge records (kinds 'edge' and, reaching the boundary,
    'edge_boundary') are exactly the interior edges of type k != 1, with their k."""
    expected = {e: k for e, k in interior_edge_types(tets, f, g).items() if k != 1}
    got = {tuple(sorted(r.simplex)): r.params[0] for r in census.records if r.kind in ("edge", "edge_boundary")}
    assert got == expected


def test_freudenthal_box_matches_cli(tmp_path, catalog):
    points, tets = kuhn_box(5, 4, 4)
    rng = np.random.default_rng(7)
    f, g = rng.random(len(points)), rng.random(len(points))
    census = check_against_cli(tmp_path, points, tets, f, g, catalog)
    assert census.boundary_simplices > 0
    kinds = {r.kind for r in census.records}
    assert "edge" in kinds and "vertex" in kinds
    # The simplices of the boundary are records too, each with a signature.
    assert "boundary_vertex" in kinds and "boundary_edge" in kinds
    assert all(r.signature for r in census.records)
    # Interior edges whose fiber reaches the boundary carry a marked signature.
    assert any(r.boundary_signature and "*" in r.boundary_signature for r in census.records)
    check_edges(census, tets, f, g)
    # Interior vertices of the box are those off its faces.
    for r in census.records:
        if r.kind in ("vertex", "vertex_boundary"):
            x, y, z = points[r.simplex[0]]
            assert 0 < x < 5 and 0 < y < 4 and 0 < z < 4


@pytest.mark.parametrize("name", ["T3", "S3_600cell"])
def test_closed_fixture_matches_cli(tmp_path, catalog, name):
    n, tets = read_tet(ROOT / "fixtures" / "meshes" / f"{name}.tet")
    rng = np.random.default_rng(3)
    f, g = rng.random(n), rng.random(n)
    points = np.zeros((n, 3))
    census = check_against_cli(tmp_path, points, tets, f, g, catalog)
    assert census.boundary_simplices == 0 and census.uncatalogued == 0
    # Within the catalogue's bounds every neighbourhood is an entry (completeness).
    assert not [r for r in census.records if r.outcome == "missing"]
    assert any(r.outcome == "found" for r in census.records)
    check_edges(census, tets, f, g)


def test_integer_dtypes_and_no_catalogue():
    points, tets = kuhn_box(3, 3, 3)
    f = np.arange(len(points)) % 7
    g = (np.arange(len(points)) * 5) % 11
    a = reebcat.classify(points, tets.astype(np.int32), f.astype(np.int16), g)
    b = reebcat.classify(points.tolist(), tets.tolist(), f.astype(float), g.astype(float))
    assert [(r.name, r.signature) for r in a.records] == [(r.name, r.signature) for r in b.records]
    assert {r.outcome for r in a.records} <= {"unchecked", "uncatalogued"}


def test_library_box_is_the_numpy_box():
    points, tets = reebcat.freudenthal_box(3, 2, 4)
    p2, t2 = kuhn_box(3, 2, 4)
    assert np.array_equal(points, p2)
    assert sorted(map(tuple, np.sort(tets, axis=1))) == sorted(map(tuple, np.sort(t2, axis=1)))


def test_meshio_mesh(tmp_path, catalog):
    meshio = pytest.importorskip("meshio")
    points, tets = kuhn_box(3, 3, 2)
    rng = np.random.default_rng(11)
    f, g = rng.random(len(points)), rng.random(len(points))
    mesh = meshio.Mesh(points, [("tetra", tets), ("triangle", tets[:3, :3])], point_data={"f": f, "g": g})
    a = reebcat.classify(mesh, "f", "g", catalog=catalog)
    b = reebcat.classify(points, tets, f, g, catalog=catalog)
    assert records_as_cli(a) == records_as_cli(b)
    # The CLI reads the VTU file meshio writes.
    path = tmp_path / "mesh.vtu"
    meshio.write(path, meshio.Mesh(points, [("tetra", tets)], point_data={"f": f, "g": g}))
    from helpers import CATALOG, cli
    import json
    js = json.loads(cli("classify", path, "--fields", "f,g", "--catalog", CATALOG, "--json", ok=(0, 1)).stdout)
    assert records_as_cli(a) == cli_records(js)
    with pytest.raises(reebcat.ReebcatError, match="no point-data field 'h'"):
        reebcat.classify(mesh, "f", "h")
    with pytest.raises(reebcat.ReebcatError, match="hexahedron"):
        reebcat.classify(meshio.Mesh(points, [("hexahedron", np.zeros((1, 8), int))]), "f", "g")
