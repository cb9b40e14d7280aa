"""What the arrays may be (issue 27, item 12; issue 26, item 3): vertex ids of an
integer dtype only (a float array is refused even when whole), uint64 ids
reported as their value, fields that convert to float64 exactly (complex,
longdouble, strings and integers beyond 2^53 refused), grids of the right shape;
and counts checked before anything is copied."""

import numpy as np
import pytest

import reebcat
from helpers import kuhn_box


@pytest.fixture(scope="module")
def box():
    points, tets = kuhn_box(2, 2, 2)
    rng = np.random.default_rng(4)
    return points, tets, rng.random(len(points)), rng.random(len(points))


def names(census):
    return [(r.name, r.signature, r.outcome) for r in census.records]


@pytest.mark.parametrize("ids", [
    lambda t: t.astype(float) + 0.4,   # truncated silently before
    lambda t: t.astype(float),         # whole, but a float array all the same
    lambda t: t.astype(np.float32),
    lambda t: t.astype(bool),
    lambda t: t.astype(str),
    lambda t: t.astype(complex),
])
def test_vertex_ids_must_be_integers(box, ids):
    points, tets, f, g = box
    with pytest.raises(reebcat.ReebcatError, match=r"tetrahedra: vertex ids of dtype .*must be integers"):
        reebcat.classify(points, ids(tets), f, g)


@pytest.mark.parametrize("dtype", [np.int8, np.int16, np.int32, np.uint16, np.uint32, np.uint64])
def test_every_integer_dtype_gives_the_same_census(box, dtype):
    points, tets, f, g = box
    assert names(reebcat.classify(points, tets.astype(dtype), f, g)) == names(reebcat.classify(points, tets, f, g))


def test_a_uint64_id_is_reported_as_its_value(box):
    points, tets, f, g = box
    bad = tets.astype(np.uint64)
    bad[3, 2] = np.uint64(2**64 - 1)
    with pytest.raises(reebcat.ReebcatError, match=r"tetrahedron 3 uses vertex 18446744073709551615, but there are only 27"):
        reebcat.classify(points, bad, f, g)
    bad[3, 2] = np.uint64(2**63)
    with pytest.raises(reebcat.ReebcatError, match=r"uses vertex 9223372036854775808,"):
        reebcat.reeb_space(points, bad, f, g)


def test_more_tetrahedra_than_a_manifold_holds_are_refused_before_copying(box):
    points, tets, f, g = box
    # A broadcast view: 2^40 rows cost nothing until copied (copying aborted the interpreter).
    huge = np.broadcast_to(tets[0], (2**40, 4))
    with pytest.raises(reebcat.ReebcatError, match=r"1099511627776 tetrahedra on 27 vertices.*at most n\(n-1\)\(n-2\)/12 = 1462"):
        reebcat.classify(points, huge, f, g)


@pytest.mark.parametrize("field,message", [
    (lambda f: f + 0j, r"field 'f': complex values \(dtype complex128\)"),
    (lambda f: f + 1j, r"field 'f': complex values"),
    (lambda f: f.astype(str), r"field 'f': values of dtype <U\d+ are not numbers"),
    (lambda f: np.array([object()] * len(f)), r"field 'f': values of dtype object are not numbers"),
])
def test_fields_must_be_real_numbers(box, field, message):
    points, tets, f, g = box
    with pytest.raises(reebcat.ReebcatError, match=message):
        reebcat.classify(points, tets, field(f), g)


@pytest.mark.skipif(np.dtype(np.longdouble).itemsize <= 8, reason="longdouble is float64 here")
def test_longdouble_fields_are_refused(box):
    points, tets, f, g = box
    with pytest.raises(reebcat.ReebcatError, match=r"field 'g': values of dtype float128 do not convert to float64 exactly"):
        reebcat.classify(points, tets, f, g.astype(np.longdouble))


def test_integer_fields_must_be_exact_in_float64(box):
    points, tets, f, g = box
    big = np.arange(len(points), dtype=np.int64)
    assert names(reebcat.classify(points, tets, big, g)) == names(reebcat.classify(points, tets, big.astype(float), g))
    big[5] = 2**53 + 1
    with pytest.raises(reebcat.ReebcatError, match=r"field 'f': vertex 5 is the integer 9007199254740993, which float64 does not hold exactly"):
        reebcat.classify(points, tets, big, g)
    assert names(reebcat.classify(points, tets, f.astype(np.float32), g)) == names(
        reebcat.classify(points, tets, f.astype(np.float32).astype(float), g)
    )


def test_contour_tree_values_must_have_the_grids_shape():
    vol = np.random.default_rng(2).random((4, 3, 5))  # (nz, ny, nx) for the grid (5, 3, 4)
    ct = reebcat.contour_tree(vol, (5, 3, 4))
    assert reebcat.contour_tree(vol.ravel(), (5, 3, 4)).nodes == ct.nodes
    for wrong in (vol.transpose(), vol.reshape(12, 5), vol.reshape(4, 15, 1)):
        with pytest.raises(reebcat.ReebcatError, match=r"values: an array of shape \(nz, ny, nx\) = \(4, 3, 5\)"):
            reebcat.contour_tree(wrong, (5, 3, 4))
    with pytest.raises(reebcat.ReebcatError, match=r"values: complex values"):
        reebcat.contour_tree(vol + 0j, (5, 3, 4))
    with pytest.raises(reebcat.ReebcatError, match=r"measure 'tallness': expected"):
        reebcat.contour_tree(vol, (5, 3, 4), measure="tallness")
