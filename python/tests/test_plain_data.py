"""Records as plain data (issue 26, item 3): Entry, Record, Census and
ContourTree convert to dicts (JSON-serialisable), pickle, and Entry is hashable;
the census converts to a pandas DataFrame; ContourTree has its branches and
persistence pairs as NumPy arrays; classify takes what read_mesh returns. Each
compared with the CLI's --json output on the same input."""

import json
import math
import pickle

import numpy as np
import pytest

import reebcat
from helpers import CATALOG, cli, cli_census, cli_outcome, kuhn_box, write_vtk


def lookup_json(*query):
    return json.loads(cli("lookup", "--catalog", CATALOG, *query, "--json").stdout)


def entry_as_cli(d):
    """An Entry.to_dict() in the terms of `lookup --json`."""
    domain, dtp, pairing = d["representative"]
    return {
        "id": d["id"], "name": d["name"], "kind": d["kind"], "jacobi_type": d["jacobi_type"],
        "sheets": d["sheets"], "orientable": d["orientable"],
        "multiplicity": {"orientable": d["multiplicity"][0], "non_orientable": d["multiplicity"][1]},
        "class": d["class_id"], "equivalent_to": d["equivalent_to"], "signature": d["signature"],
        "representative": {"domain": domain, "dtp": dtp, "pairing": [list(p) for p in pairing]},
    }


def cli_entry(e):
    keys = ("id", "name", "kind", "jacobi_type", "sheets", "orientable", "multiplicity", "class", "equivalent_to", "representative")
    return dict({k: e[k] for k in keys}, signature=e["signature"]["text"])


@pytest.mark.parametrize("query", [("--edge", "3"), ("--signature", "R[0-1] J0:2@0 R[0-0,1-0] J2:1")])
def test_entries_to_dict_are_the_clis_records(catalog, query):
    flags = dict(zip(query[::2], query[1::2]))
    got = catalog.lookup(edge=int(flags["--edge"])) if "--edge" in flags else catalog.lookup(flags["--signature"])
    js = lookup_json(*query)
    assert got and [entry_as_cli(e.to_dict()) for e in got] == [cli_entry(e) for e in js]
    # JSON and back, and the constructor, give the same entries.
    for e in got:
        d = json.loads(json.dumps(e.to_dict()))
        assert entry_as_cli(d) == entry_as_cli(e.to_dict())
        assert reebcat.Entry(**e.to_dict()) == e


def test_entries_are_hashable_and_pickle(catalog):
    entries = catalog.entries
    assert len(set(entries)) == len(entries)
    by_entry = {e: e.id for e in entries}
    assert all(by_entry[catalog.entry(e.id)] == e.id for e in entries[:50])
    back = pickle.loads(pickle.dumps(entries))
    assert back == entries and [hash(e) for e in back] == [hash(e) for e in entries]


@pytest.fixture(scope="module")
def box_census(tmp_path_factory, catalog):
    points, tets = kuhn_box(3, 3, 2)
    rng = np.random.default_rng(21)
    f, g = rng.random(len(points)), rng.random(len(points))
    tmp = tmp_path_factory.mktemp("plain")
    return reebcat.classify(points, tets, f, g, catalog=catalog), cli_census(tmp, points, tets, f, g)


def test_census_to_dict_is_json_and_the_clis(box_census):
    census, js = box_census
    d = json.loads(json.dumps(census.to_dict()))
    assert len(d["records"]) == len(js["items"]) > 0
    for r, it in zip(d["records"], js["items"]):
        assert (r["kind"], r["simplex"], r["params"], r["jacobi_type"]) == (it["kind"], it["simplex"], it["params"], it["jacobi_type"])
        assert (r["signature"] or None, r["boundary_signature"]) == (it["signature"], it["boundary_signature"])
        tag, entry, cls, entries = cli_outcome(it["outcome"])
        assert (r["outcome"], r["entry"], r["entries"]) == (tag, entry, entries)
        if tag == "known_class":
            assert r["class_id"] == cls
    totals = js["totals"]
    assert (d["boundary_simplices"], d["uncatalogued"], d["separated_crossings"]) == (
        totals["boundary_simplices"], totals["uncatalogued"], totals["separated_crossings"])
    assert sum(row[3] for row in d["counts"]) == totals["items"]
    assert {tuple(row[:3]): row[3] for row in d["counts"]} == census.counts()


def test_census_records_pickle_and_rebuild(box_census):
    census, _ = box_census
    for c in (pickle.loads(pickle.dumps(census)), reebcat.Census(**census.to_dict())):
        assert c.records == census.records and c.counts() == census.counts()
        assert (c.boundary_simplices, c.uncatalogued, c.separated_crossings) == (
            census.boundary_simplices, census.uncatalogued, census.separated_crossings)
    r = census.records[0]
    assert reebcat.Record(**r.to_dict()) == r and pickle.loads(pickle.dumps(r)) == r
    assert r.to_dict()["simplex"] == r.simplex


def test_census_to_pandas(box_census):
    pd = pytest.importorskip("pandas")
    census, js = box_census
    df = census.to_pandas()
    assert isinstance(df, pd.DataFrame) and len(df) == len(js["items"])
    assert list(df.columns) == list(census.records[0].to_dict())
    assert df["kind"].tolist() == [it["kind"] for it in js["items"]]
    assert [list(s) for s in df["simplex"]] == [it["simplex"] for it in js["items"]]
    assert df["outcome"].tolist() == [it["outcome"]["status"] for it in js["items"]]


def test_classify_takes_what_read_mesh_returns(tmp_path, catalog):
    points, tets = kuhn_box(3, 2, 2)
    x, y, z = points.T
    f, g = x + 0.31 * y * z + 0.01 * np.sin(7 * x * y), y - 0.23 * x * z + 0.01 * np.cos(5 * z)
    path = tmp_path / "mesh.vtk"
    write_vtk(path, points, tets, {"f": f, "g": g})
    mesh = reebcat.read_mesh(path)
    a = reebcat.classify(mesh, "f", "g", catalog=catalog)
    b = reebcat.classify(points, tets, f, g, catalog=catalog)
    assert a.records == b.records and len(a) > 0
    js = json.loads(cli("classify", path, "--fields", "f,g", "--catalog", CATALOG, "--json", ok=(0, 1)).stdout)
    assert [(r.kind, list(r.simplex)) for r in a.records] == [(it["kind"], it["simplex"]) for it in js["items"]]
    assert reebcat.reeb_space(mesh, "f", "g") == reebcat.reeb_space(points, tets, f, g)
    with pytest.raises(reebcat.ReebcatError, match=r"no point-data field 'h' \(fields: f, g\)"):
        reebcat.classify(mesh, "f", "h")


@pytest.mark.parametrize("measure", ["height", "volume", "subtree-height"])
def test_contour_tree_branches_and_pairs_are_the_clis(tmp_path, measure):
    nx, ny, nz = 7, 6, 5
    vol = np.random.default_rng(9).random((nz, ny, nx))
    raw = tmp_path / "field.raw"
    vol.astype("<f8").tofile(raw)
    js = json.loads(cli("contour-tree", "--grid", f"{nx}x{ny}x{nz}", "--dtype", "f64", raw, "--json", "--pairs", "--measure", measure).stdout)
    ct = reebcat.contour_tree(vol, (nx, ny, nz), measure=measure)
    assert ct.measure == js["measure"] == measure
    b = ct.branches
    assert b.dtype.names == ("extremum", "saddle", "parent", "importance") and len(b) == len(js["branches"])
    for row, arcs, want in zip(b, ct.branch_arcs, js["branches"]):
        assert (row["extremum"], row["saddle"]) == (want["extremum"], want["saddle"])
        assert row["parent"] == (-1 if want["parent"] is None else want["parent"])
        assert row["importance"] == (math.inf if want["importance"] is None else want["importance"])
        assert arcs == want["arcs"]
    p = js["persistence"]
    assert ct.sublevel_pairs.shape == (len(p["sublevel"]), 2) and ct.sublevel_pairs.tolist() == p["sublevel"]
    assert ct.superlevel_pairs.tolist() == p["superlevel"]
    assert list(ct.essential_pair) == p["essential"]
    # Independent: every pair is born before it dies, and one pair per minimum but the global one.
    assert np.all(ct.sublevel_pairs[:, 0] <= ct.sublevel_pairs[:, 1])
    assert len(ct.sublevel_pairs) == ct.kinds.count("min") - 1
    assert len(ct.superlevel_pairs) == ct.kinds.count("max") - 1
    back = pickle.loads(pickle.dumps(ct))
    assert (back.nodes, back.arcs, back.branch_arcs, back.essential_pair) == (ct.nodes, ct.arcs, ct.branch_arcs, ct.essential_pair)
    assert np.array_equal(back.branches, ct.branches) and np.array_equal(back.sublevel_pairs, ct.sublevel_pairs)
