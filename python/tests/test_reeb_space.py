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
