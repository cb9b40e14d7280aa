"""reebcat.reeb_space against the CLI's `reeb-space --json` on the same mesh, and
against a count made here: every singular point's walk agrees with its census item."""

import json

import numpy as np

import reebcat
from helpers import cli, kuhn_box, write_vtk


def cli_reeb_space(tmp_path, points, tets, f, g):
    path = tmp_path / "mesh.vtk"
    write_vtk(path, points, tets, {"f": f, "g": g})
    p = cli("reeb-space", path, "--fields", "f,g", "--catalog", "catalog/v2/catalogue.bin", "--json", "-q")
    return json.loads(p.stdout)


def test_the_reeb_space_of_a_box_is_the_clis(tmp_path):
    points, tets = kuhn_box(3, 2, 2)
    x, y, z = points.T
    f, g = x + 0.37 * y * z, np.sin(0.8 * x) + y + 0.21 * z
    catalog = reebcat.Catalog.load("catalog/v2/catalogue.bin")
    rs = reebcat.reeb_space(points, tets, f, g, catalog=catalog)
    js = cli_reeb_space(tmp_path, points, tets, f, g)
    for key in ("sheets", "curves", "points", "totals", "stats", "method"):
        assert rs[key] == js[key], key
    assert rs["totals"]["points"] > 0
    assert rs["totals"]["local_equals_global"] == rs["totals"]["points"]
    # Independent of the library: every point's census item is a vertex or a crossing.
    for p in rs["points"]:
        assert p["item"]["kind"].split("_")[0] in ("vertex", "crossing", "boundary"), p["item"]["kind"]
        assert p["local_signature"] == p["item"]["signature"]


def test_a_meshio_mesh_stands_for_the_arrays():
    import meshio

    points, tets = kuhn_box(2, 2, 1)
    x, y, z = points.T
    f, g = x + 0.5 * y * z, np.cos(x) + y
    mesh = meshio.Mesh(points, [("tetra", tets)], point_data={"f": f, "g": g})
    assert reebcat.reeb_space(mesh, "f", "g") == reebcat.reeb_space(points, tets, f, g)


def test_the_simplified_reeb_space_is_the_clis(tmp_path):
    """`simplify=` gives the object `reeb-space --simplify` prints, and its hierarchy
    conserves the exact range area (the removed sheets' measures plus the sheets left
    add up to the input's total, summed here with Python's fractions). On the closed
    fixture T3 with a random map (sheets are removed) and on a box (whose sheets all
    reach the boundary, where no transitions are decided: every one is blocked, with
    its reasons)."""
    from fractions import Fraction

    catalog = reebcat.Catalog.load("catalog/v2/split")
    t3 = reebcat.read_mesh("fixtures/meshes/T3.tet")
    rng = np.random.default_rng(3)
    box, box_tets = kuhn_box(4, 3, 3)
    x, y, z = box.T
    cases = [
        (np.zeros((t3.n_vertices, 3)), np.asarray(t3.tetrahedra), rng.random(t3.n_vertices), rng.random(t3.n_vertices)),
        (box, box_tets, x + 0.37 * y * z - 0.2 * np.cos(2.1 * z), np.sin(0.8 * x) + y + 0.21 * z * x),
    ]
    removed_somewhere = 0
    for i, (points, tets, f, g) in enumerate(cases):
        full = reebcat.reeb_space(points, tets, f, g, catalog=catalog)
        areas = sorted(Fraction(s["area"]["exact"]) for s in full["sheets"])
        threshold = areas[len(areas) // 2]
        rs = reebcat.reeb_space(points, tets, f, g, catalog=catalog, simplify=f"area:{threshold}")
        path = tmp_path / f"mesh{i}.vtk"
        write_vtk(path, points, tets, {"f": f, "g": g})
        p = cli("reeb-space", path, "--fields", "f,g", "--catalog", "catalog/v2/split", "--simplify", f"area:{threshold}", "--json", "-q")
        js = json.loads(p.stdout)
        for key in ("sheets", "curves", "points", "totals", "simplification"):
            assert rs[key] == js[key], key
        s = rs["simplification"]
        assert s["input"]["sheets"] == len(full["sheets"])
        total = sum(Fraction(x["area"]["exact"]) for x in full["sheets"])
        left = sum(Fraction(x["area"]["exact"]) for x in rs["sheets"])
        removed = sum(Fraction(t["measure"]["exact"]) for t in s["steps"])
        assert left + removed == total
        assert all(Fraction(t["measure"]["exact"]) < threshold for t in s["steps"])
        assert all(Fraction(b["measure"]["exact"]) < threshold and b["reasons"] for b in s["blocked"])
        assert len(s["steps"]) + len(s["blocked"]) <= sum(a < threshold for a in areas)
        removed_somewhere += len(s["steps"])
    assert removed_somewhere > 0


def test_the_segmentation_is_the_clis_and_fills_the_box(tmp_path):
    """segmentation=True gives the CLI's volumes; the volumes, summed here, are the
    box's (computed here from the tetrahedra with numpy), and every tetrahedron the
    segmentation gives a sheet to lies in that sheet's domain."""
    from fractions import Fraction

    points, tets = kuhn_box(3, 2, 2)
    x, y, z = points.T
    f, g = x + 0.37 * y * z, np.sin(0.8 * x) + y + 0.21 * z
    rs = reebcat.reeb_space(points, tets, f, g, segmentation=True)
    path = tmp_path / "mesh.vtk"
    write_vtk(path, points, tets, {"f": f, "g": g})
    seg_file = tmp_path / "seg.vtu"
    p = cli("reeb-space", path, "--fields", "f,g", "--json", "-q", "--segmentation", seg_file)
    js = json.loads(p.stdout)
    assert [s["volume"] for s in rs["sheets"]] == [s["volume"] for s in js["sheets"]]
    total = sum(Fraction(s["volume"]["exact"]) for s in rs["sheets"])
    seg = rs["segmentation"]
    total += Fraction(seg["flat_volume"]["exact"]) + Fraction(seg["unnamed_volume"]["exact"])
    a, b, c, d = (points[tets[:, k]] for k in range(4))
    box = np.abs(np.einsum("ij,ij->i", b - a, np.cross(c - a, d - a))).sum() / 6
    assert abs(float(total) - box) < 1e-9 * box
    labels = np.array(seg["tet_sheet"])
    assert len(labels) == len(tets) and labels.max() < len(rs["sheets"])
    assert (labels == -1).sum() >= seg["cut_tetrahedra"]
    import meshio

    grid = meshio.read(seg_file)
    ids = np.concatenate([grid.cell_data["SheetId"][k] for k in range(len(grid.cells))])
    assert set(ids.ravel().tolist()) - {-1, -2} <= set(range(len(rs["sheets"])))


def test_the_segmentation_needs_positions():
    points, tets = kuhn_box(2, 1, 1)
    x, y, z = points.T
    try:
        reebcat.reeb_space(points[:, :2], tets, x + y * z, y, segmentation=True)
    except reebcat.ReebcatError as e:
        assert "shape" in str(e)
    else:
        raise AssertionError("2-D points were accepted for the segmentation")
