"""reebcat: local Reeb space structures of bivariate PL maps on triangulated 3-manifolds.

The native module ``reebcat._reebcat`` (Rust, PyO3) does all the work; this file
re-exports it and adds only the conversion of a ``meshio.Mesh`` into arrays.

* ``Catalog.load(path)``: the published catalogue, ``lookup(signature | vertex star | edge)``.
* ``classify(points, tetrahedra, f, g, catalog=...)`` or ``classify(mesh, "f", "g", catalog=...)``
  (``mesh`` from :func:`read_mesh`, or a ``meshio.Mesh``): the census of a mesh's singular
  neighbourhoods, one ``Record`` per simplex; ``Census.to_dict()``, ``.to_pandas()``.
* ``reeb_space(points, tetrahedra, f, g, catalog=...)`` or ``reeb_space(mesh, "f", "g", ...)``:
  the global Reeb space (sheets, Jacobi curves, singular points) as the dict of
  ``reebcat reeb-space --json`` (docs/REEB_SPACE.md).
* ``contour_tree(values, shape)``: the contour tree of a scalar field on a grid, its
  branches and persistence pairs as NumPy arrays.
* ``read_mesh(path)``, ``freudenthal_box(nx, ny, nz)``: meshes as NumPy arrays.

Errors are ``ReebcatError`` (a ``ValueError``) with the library's message verbatim.
Long calls release the GIL and stop on Ctrl-C (``KeyboardInterrupt``). Records
(``Entry``, ``Record``, ``Census``, ``ContourTree``) pickle, and ``to_dict()`` gives
plain, JSON-serialisable data.
"""

from ._reebcat import (
    Catalog,
    Census,
    ContourTree,
    Entry,
    MeshData,
    Record,
    ReebcatError,
    __version__,
    contour_tree,
    freudenthal_box,
    read_mesh,
)
from ._reebcat import classify as _classify
from ._reebcat import _reeb_space


# meshio cell types of dimension below 3: boundary faces, edges and points that
# mesh generators store beside the tetrahedra; they are not part of the domain.
_LOWER_DIMENSIONAL = {
    "vertex", "line", "line3", "triangle", "triangle6", "triangle7",
    "quad", "quad8", "quad9", "polygon",
}


def from_meshio(mesh, f, g):
    """The arrays ``(points, tetrahedra, f values, g values)`` of a ``meshio.Mesh``
    and the names of two of its point-data fields.

    Cells of dimension below 3 are skipped; any other cell type than ``tetra`` is
    an error, as in the library's own readers.
    """
    import numpy as np

    other = sorted({c.type for c in mesh.cells} - _LOWER_DIMENSIONAL - {"tetra"})
    if other:
        raise ReebcatError(
            f"meshio mesh: cells of type {', '.join(other)}; only tetrahedra (tetra) are supported"
        )
    blocks = [np.asarray(c.data) for c in mesh.cells if c.type == "tetra"]
    if not blocks:
        raise ReebcatError("meshio mesh: no tetra cells")
    for name in (f, g):
        if name not in mesh.point_data:
            fields = ", ".join(mesh.point_data) or "none"
            raise ReebcatError(f"meshio mesh: no point-data field '{name}' (fields: {fields})")
    return mesh.points, np.concatenate(blocks), mesh.point_data[f], mesh.point_data[g]


def from_mesh_data(mesh, f, g):
    """The arrays ``(points, tetrahedra, f values, g values)`` of a :class:`MeshData`
    (what :func:`read_mesh` returns) and the names of two of its fields; a file
    without positions (``.tet``) gives points of shape ``(n, 0)``."""
    import numpy as np

    points = mesh.points
    if points is None:
        points = np.zeros((mesh.n_vertices, 0))
    return points, mesh.tetrahedra, mesh.field(f), mesh.field(g)


def _mesh_args(what, args):
    """The four arrays of ``(points, tetrahedra, f, g)``, ``(MeshData, f_name, g_name)``
    or ``(meshio.Mesh, f_name, g_name)``."""
    if len(args) == 3 and isinstance(args[0], MeshData):
        args = from_mesh_data(*args)
    elif len(args) == 3 and hasattr(args[0], "cells") and hasattr(args[0], "point_data"):
        args = from_meshio(*args)
    if len(args) != 4:
        raise TypeError(
            f"{what}() takes (points, tetrahedra, f, g), (MeshData, f_name, g_name) or "
            f"(meshio.Mesh, f_name, g_name), got {len(args)} positional arguments"
        )
    return args


def reeb_space(*args, catalog=None, simplify=None, sheets=None, segmentation=False):
    """reeb_space(points, tetrahedra, f, g, *, catalog=None, simplify=None, sheets=None, segmentation=False) -> dict
    reeb_space(mesh, f_name, g_name, *, catalog=None, simplify=None, sheets=None, segmentation=False) -> dict

    The Reeb space of a mesh with a bivariate map, as ``reebcat reeb-space --json``
    (docs/REEB_SPACE.md): ``sheets`` (exact areas as ``{"exact": "p/q", "decimal":
    ...}``), ``curves``, ``points`` (each with its census item and catalogue outcome),
    ``stats`` and ``totals``. The arrays as for :func:`classify`. With
    ``simplify="area:0.01"`` (sheets of smaller exact area removed) or ``sheets=N``
    (keep N), the Reeb space simplified through the catalogue's transitions, with
    its ``simplification`` (the hierarchy), as ``reeb-space --simplify``; that needs
    a ``catalog``. With ``segmentation=True`` (or ``simplify="volume:T"``) ``points``
    must be the (n, 3) vertex positions: every sheet gets its exact ``volume`` and
    ``segmentation`` its counts and ``tet_sheet``, per tetrahedron its sheet (``-1``
    cut into pieces or without a sheet, ``-2`` flat), as ``reeb-space --segmentation``.
    """
    import json

    return json.loads(
        _reeb_space(*_mesh_args("reeb_space", args), catalog=catalog, simplify=simplify, sheets=sheets, segmentation=segmentation)
    )


def classify(*args, catalog=None):
    """classify(points, tetrahedra, f, g, *, catalog=None) -> Census
    classify(mesh, f_name, g_name, *, catalog=None) -> Census

    The census of every singular neighbourhood (vertex, Jacobi edge, crossing) of
    a mesh with a bivariate map, as ``reebcat classify``. ``points`` has one row
    per vertex (only its length is used), ``tetrahedra`` is an (m, 4) array of
    integer vertex ids, ``f`` and ``g`` hold one real value per vertex. What
    :func:`read_mesh` returns, or a ``meshio.Mesh``, with the names of two of its
    point-data fields may stand for the four arrays. Without a ``catalog`` every
    outcome is ``'unchecked'``. Ctrl-C stops it with ``KeyboardInterrupt``.
    """
    return _classify(*_mesh_args("classify", args), catalog=catalog)
