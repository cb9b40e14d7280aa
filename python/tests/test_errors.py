"""Errors are ReebcatError with the message the CLI prints after 'error: '."""

import numpy as np
import pytest

import reebcat
from helpers import CATALOG, cli_error, kuhn_box, write_vtk


def message(excinfo):
    return str(excinfo.value)


def test_is_a_value_error():
    assert issubclass(reebcat.ReebcatError, ValueError)


def test_missing_catalogue_file(tmp_path):
    path = tmp_path / "none.json"
    with pytest.raises(reebcat.ReebcatError) as e:
        reebcat.Catalog.load(path)
    assert message(e) == cli_error("lookup", "--catalog", path, "--edge", "0")


def test_corrupt_catalogue_file(tmp_path):
    path = tmp_path / "bad.json"
    path.write_text('{"schema_version": 2, "entries": [')
    with pytest.raises(reebcat.ReebcatError) as e:
        reebcat.Catalog.load(path)
    assert message(e) == cli_error("lookup", "--catalog", path, "--edge", "0")


@pytest.mark.parametrize(
    "kwargs,flags",
    [
        ({"edge": 2, "pairing": "0-1"}, ("--edge", "2", "--pairing", "0-1")),
        ({"edge": 2, "pairing": "0-1,1-2"}, ("--edge", "2", "--pairing", "0-1,1-2")),
        ({"signature": "R[0-"}, ("--signature", "R[0-")),
        ({"vertex": "0 1 2;0 1 3;0 2 3;1 2 3", "dtp": "v0 v1", "pairing": ""}, ("--vertex", "0 1 2;0 1 3;0 2 3;1 2 3", "--dtp", "v0 v1", "--pairing", "")),
    ],
)
def test_bad_lookups(catalog, kwargs, flags):
    with pytest.raises(reebcat.ReebcatError) as e:
        catalog.lookup(**kwargs)
    assert message(e) == cli_error("lookup", "--catalog", CATALOG, *flags)


def test_malformed_mesh_file(tmp_path):
    path = tmp_path / "bad.tet"
    path.write_text("5 2 1 bad\n0 1 2 3\n0 1 2 9\n")
    with pytest.raises(reebcat.ReebcatError) as e:
        reebcat.read_mesh(path)
    assert message(e) == cli_error("classify", path, "--random-map", "1")


def test_non_manifold_arrays(tmp_path):
    points, tets = kuhn_box(1, 1, 1)
    tets = np.concatenate([tets, tets[:1]])  # a repeated tetrahedron
    f = g = np.arange(len(points), dtype=float)
    with pytest.raises(reebcat.ReebcatError) as e:
        reebcat.classify(points, tets, f, g)
    path = tmp_path / "bad.vtk"
    write_vtk(path, points, tets, {"f": f, "g": g})
    cli_msg = cli_error("classify", path, "--fields", "f,g")
    # The context differs (array input has no file and line); the defect is the same.
    assert message(e).startswith("mesh: not a 3-manifold: ")
    assert message(e).split("not a 3-manifold: ")[1] == cli_msg.split("not a 3-manifold: ")[1]


def test_array_checks():
    points, tets = kuhn_box(1, 1, 1)
    f = np.zeros(len(points))
    with pytest.raises(reebcat.ReebcatError, match="field 'g' has 3 values for 8 vertices"):
        reebcat.classify(points, tets, f, f[:3])
    with pytest.raises(reebcat.ReebcatError, match="tetrahedron 0 uses vertex -1"):
        reebcat.classify(points, np.full((1, 4), -1), f, f)
    with pytest.raises(reebcat.ReebcatError, match=r"shape \(m, 4\)"):
        reebcat.classify(points, tets[:, :3], f, f)
    with pytest.raises(reebcat.ReebcatError, match="non-finite"):
        reebcat.classify(points, tets, f + np.inf, f)


def test_nan_in_scalar_field(tmp_path):
    vol = np.zeros((2, 2, 3))
    vol[1, 0, 2] = np.nan
    raw = tmp_path / "nan.raw"
    vol.astype("<f8").tofile(raw)
    with pytest.raises(reebcat.ReebcatError) as e:
        reebcat.contour_tree(vol, (3, 2, 2))
    cli_msg = cli_error("contour-tree", "--grid", "3x2x2", "--dtype", "f64", raw)
    # The context differs (the file, or 'values'); the sample named is the same.
    assert cli_msg.startswith(f"{raw}: ")
    assert message(e) == "values: " + cli_msg[len(f"{raw}: "):]
    assert "sample 8 at (x, y, z) = (2, 0, 1) is NaN" in message(e)


def test_wrong_sample_count():
    with pytest.raises(reebcat.ReebcatError, match="scalar field has 7 values but the domain has 8 vertices"):
        reebcat.contour_tree(np.zeros(7), (2, 2, 2))


def test_bad_grid():
    with pytest.raises(reebcat.ReebcatError, match="grid 0x2x2"):
        reebcat.contour_tree(np.zeros(4), (0, 2, 2))


def test_lengths_are_checked_before_any_array_is_copied():
    # Broadcast views cost nothing until copied; copying them ran out of memory and
    # aborted the interpreter (issue 27, item 1).
    import numpy as np

    points, tets = reebcat.freudenthal_box(1, 1, 1)
    huge = np.broadcast_to(0.5, (2**31,))
    with pytest.raises(reebcat.ReebcatError, match="field 'f' has 2147483648 values for 8 vertices"):
        reebcat.classify(points, tets, huge, np.zeros(len(points)))
    with pytest.raises(reebcat.ReebcatError, match="field 'g' has 2147483648 values"):
        reebcat.reeb_space(points, tets, np.zeros(len(points)), huge)
    with pytest.raises(reebcat.ReebcatError, match="1099511627776 values but the domain has 27 vertices"):
        reebcat.contour_tree(np.broadcast_to(0.5, (2**40,)), (3, 3, 3))
