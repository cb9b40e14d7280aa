"""Type stubs of reebcat (the native module reebcat._reebcat and the meshio wrapper)."""

from os import PathLike
from typing import Any, Dict, Optional, Sequence, Tuple, Union, final

import numpy as np
import numpy.typing as npt

__version__: str


_StrPath = Union[str, "PathLike[str]"]

class ReebcatError(ValueError):
    """An error reported by the library, with its message verbatim (the CLI
    prints the same message after 'error: ')."""

@final
class Entry:
    """One catalogue entry: a class of local Reeb space neighbourhood at one site."""

    id: str
    """Stable id, e.g. 'V6-3c6e4a7ead'."""
    name: str
    """Readable name in the thesis's style."""
    kind: str
    """'edge', 'crossing', 'vertex', or a kind meeting the boundary."""
    params: list[int]
    """[k] for an edge, [k, m] for a crossing, [n] for a vertex."""
    jacobi_type: str
    """Vertex Jacobi type, e.g. '(0,2)'; for edges and crossings the labels."""
    sheets: list[int]
    """Component counts per region of the walk, R0, J0, R1, J1, ..."""
    orientable: bool
    """Whether some orientable outer pairing realises it."""
    multiplicity: Tuple[int, int]
    """(orientable, non-orientable) raw configurations giving the class."""
    class_id: str
    """Id of the degree-independent class (equal signature graphs share it)."""
    equivalent_to: Optional[str]
    """For a vertex entry that is a point on a Jacobi edge: the edge entry's id."""
    signature: str
    """Canonical signature graph as text."""
    representative: Tuple[str, str, list[Tuple[int, int]]]
    """A representative input: (domain, DTP half word, outer pairing as pairs of exit points)."""
    def __new__(
        cls,
        id: str,
        name: str,
        kind: str,
        params: list[int],
        jacobi_type: str,
        sheets: list[int],
        orientable: bool,
        multiplicity: Tuple[int, int],
        class_id: str,
        equivalent_to: Optional[str],
        signature: str,
        representative: Tuple[str, str, list[Tuple[int, int]]],
    ) -> "Entry":
        """An entry from its fields: ``Entry(**e.to_dict()) == e`` (pickling uses it)."""
    def to_dict(self) -> Dict[str, Any]:
        """The fields as plain, JSON-serialisable values, keyed by attribute name."""
    def __hash__(self) -> int: ...
    def __eq__(self, other: object, /) -> bool: ...
    def __reduce__(self) -> Tuple[Any, Tuple[Any, ...]]: ...

@final
class Catalog:
    """A catalogue with its lookup index: the split form (a folder with
    manifest.json, read through its index) or a single file (JSON or binary)."""

    @staticmethod
    def load(path: Optional[_StrPath] = None) -> "Catalog":
        """Opens a catalogue with the library's checks: a split catalogue's folder
        (read through its index; `reebcat catalog index DIR` builds it) or a file.
        Without a path, the CLI's default: $REEBCAT_CATALOG, else the published
        catalogue catalog/v2/split (the user's data folder, the working directory,
        the source tree)."""
    @property
    def path(self) -> str:
        """The file or folder it was loaded from."""
    @property
    def schema_version(self) -> int: ...
    @property
    def bounds(self) -> dict[str, int]:
        """{'vertex_degree', 'edge_degree', 'crossing_type'}: where the catalogue is complete."""
    @property
    def entries(self) -> list[Entry]:
        """Every entry, in catalogue order (of a split catalogue, every shard is read)."""
    def entry(self, id: str) -> Optional[Entry]:
        """The entry with this id, or None."""
    def lookup(
        self,
        signature: Optional[str] = None,
        *,
        vertex: Optional[str] = None,
        dtp: Optional[str] = None,
        pairing: Optional[str] = None,
        edge: Optional[int] = None,
    ) -> list[Entry]:
        """The entries of a signature graph (text), a vertex star (link sphere as
        triangles 'a b c;...' or a sphere code 'n:...', with dtp and pairing), or
        an edge of type k (with pairing '0-3,1-2', empty for k = 0; without one,
        every edge entry of type k), as ``reebcat lookup``; beyond the file's edge
        degree the edge-class theorem answers. Empty when nothing matches."""
    def __len__(self) -> int: ...

@final
class Record:
    """One classified neighbourhood of a mesh."""

    kind: str
    """'vertex', 'edge' or 'crossing', or a kind meeting the boundary."""
    name: str
    """The simplex as text, as in the CLI: 'vertex 12', 'edge 3-7', 'crossing 3-7 x 1-9'."""
    @property
    def simplex(self) -> Tuple[int, ...]:
        """The simplex as vertex ids: (v,), (a, b), or (a, b, p, q) for the two edges of a crossing."""
    params: list[int]
    """Vertex degree [n], edge type [k], or crossing types [k, m]."""
    jacobi_type: str
    """The vertex Jacobi type, or the labels."""
    signature: str
    """Canonical signature text ('' when the outer fiber reaches the boundary)."""
    outcome: str
    """'found', 'known_class', 'new', 'missing', 'unchecked' or 'uncatalogued'."""
    entry: Optional[str]
    """The catalogue entry's id when found."""
    class_id: Optional[str]
    """The class id: of the entry found, or of the known class beyond the bounds."""
    entries: list[str]
    """The entries of the class: [entry] when found, those at other sites for a known class."""
    boundary_signature: Optional[str]
    """For a simplex meeting the boundary: its canonical marked signature (arcs marked '*'), else None."""
    def __new__(
        cls,
        kind: str,
        name: str,
        simplex: Sequence[int],
        params: list[int],
        jacobi_type: str,
        signature: str,
        outcome: str,
        entry: Optional[str],
        class_id: Optional[str],
        entries: list[str],
        boundary_signature: Optional[str],
    ) -> "Record":
        """A record from its fields: ``Record(**r.to_dict()) == r`` (pickling uses it)."""
    def to_dict(self) -> Dict[str, Any]:
        """The fields as plain, JSON-serialisable values (``simplex`` a tuple), keyed as the arguments of ``Record``."""
    def __eq__(self, other: object, /) -> bool: ...
    def __reduce__(self) -> Tuple[Any, Tuple[Any, ...]]: ...

@final
class Census:
    """The census of a mesh."""

    records: list[Record]
    """Vertices (increasing), then edges, then crossings, as in the CLI's JSON."""
    boundary_simplices: int
    """Vertices and edges of the boundary (all examined; the singular ones are records)."""
    uncatalogued: int
    """Records of kinds without catalogue entries yet (outcome 'uncatalogued')."""
    separated_crossings: int
    """Crossings whose two singular fibers are separate Reeb space points."""
    def __new__(
        cls,
        records: Sequence[Union[Record, Dict[str, Any]]],
        boundary_simplices: int,
        uncatalogued: int,
        separated_crossings: int,
        counts: Sequence[Tuple[str, str, str, int]],
    ) -> "Census":
        """A census from its parts: ``Census(**c.to_dict())`` (pickling uses it)."""
    def counts(self) -> dict[Tuple[str, str, str], int]:
        """{(kind with parameters and type, signature, outcome): count}, the rows of the CLI's table."""
    def to_dict(self) -> Dict[str, Any]:
        """Plain, JSON-serialisable data: ``records`` (each ``Record.to_dict()``), the
        three totals, and ``counts`` as rows ``[kind, signature, outcome, count]``."""
    def to_pandas(self) -> Any:
        """The records as a ``pandas.DataFrame``, one row per record, the columns
        those of ``Record.to_dict()`` (needs pandas)."""
    def __reduce__(self) -> Tuple[Any, Tuple[Any, ...]]: ...
    def __len__(self) -> int: ...

@final
class ContourTree:
    """The contour tree of a scalar field on a grid (supernodes and superarcs),
    its branch decomposition and its persistence pairs."""

    @property
    def vertices(self) -> int:
        """Number of samples."""
    @property
    def nodes(self) -> list[int]:
        """Vertex id of each supernode, by increasing (perturbed) value."""
    @property
    def values(self) -> list[float]:
        """The value at each supernode."""
    @property
    def kinds(self) -> list[str]:
        """'min', 'max' or 'saddle' for each supernode."""
    @property
    def arcs(self) -> list[Tuple[int, int, int]]:
        """Superarcs (lower node index, upper node index, regular vertices on it)."""
    @property
    def w_diameter(self) -> int: ...
    @property
    def measure(self) -> str:
        """The branch measure: 'height', 'volume' or 'subtree-height'."""
    @property
    def branches(self) -> npt.NDArray[np.void]:
        """The branch decomposition, least important first (the master branch last):
        a structured array with fields ``extremum`` and ``saddle`` (node indices; the
        master's saddle is its other extremum), ``parent`` (-1 for the master) and
        ``importance`` (inf for the master)."""
    @property
    def branch_arcs(self) -> list[list[int]]:
        """Superarc indices of each branch, in increasing value (row i of ``branches``)."""
    @property
    def sublevel_pairs(self) -> npt.NDArray[np.float64]:
        """(k, 2) persistence pairs (birth, death) of the sublevel-set filtration (reebcat's
        split tree; TTK's join tree, gudhi's lower-star persistence), without the essential pair."""
    @property
    def superlevel_pairs(self) -> npt.NDArray[np.float64]:
        """(k, 2) pairs (birth, death) of the superlevel-set filtration (reebcat's join tree; TTK's split tree)."""
    @property
    def essential_pair(self) -> Tuple[float, float]:
        """(global minimum, global maximum), as TTK pairs them."""
    def __new__(cls, parts: Tuple[Any, ...]) -> "ContourTree":
        """A tree from the parts ``__reduce__`` gives (pickling uses it)."""
    def __reduce__(self) -> Tuple[Any, Tuple[Any, ...]]: ...

@final
class MeshData:
    """A mesh read from a file."""

    @property
    def name(self) -> str: ...
    @property
    def points(self) -> Optional[npt.NDArray[np.float64]]:
        """(n, 3) positions, or None when the format has none (.tet)."""
    @property
    def n_vertices(self) -> int: ...
    @property
    def tetrahedra(self) -> npt.NDArray[np.int64]:
        """(m, 4) vertex ids."""
    @property
    def fields(self) -> dict[str, npt.NDArray[np.float64]]:
        """Point-data fields, one value per vertex, in file order."""
    def field(self, name: str) -> npt.NDArray[np.float64]:
        """One point-data field; an unknown name is a ReebcatError naming the fields there are."""

def classify(*args: Any, catalog: Optional[Catalog] = None) -> Census:
    """classify(points, tetrahedra, f, g, *, catalog=None), classify(mesh: MeshData,
    f_name, g_name, *, catalog=None) or classify(mesh: meshio.Mesh, f_name, g_name, *,
    catalog=None): the census of every singular neighbourhood of a mesh with a
    bivariate map (``reebcat classify``). Vertex ids must have an integer dtype, the
    fields real values that convert to float64 exactly. Ctrl-C stops it."""

def reeb_space(
    *args: Any,
    catalog: Optional[Catalog] = None,
    simplify: Optional[str] = None,
    sheets: Optional[int] = None,
    segmentation: bool = False,
) -> Dict[str, Any]:
    """reeb_space(points, tetrahedra, f, g, *, catalog=None, simplify=None, sheets=None,
    segmentation=False), or a MeshData or meshio.Mesh with two field names: the Reeb space
    as the dict of ``reebcat reeb-space --json``; with ``simplify="area:T"`` (or
    ``"volume:T"``) or ``sheets=N`` simplified through the catalogue's transitions (needs
    ``catalog``); with ``segmentation=True`` (``points`` the (n, 3) positions) the sheets'
    exact volumes and the domain segmentation's ``tet_sheet``. Ctrl-C stops it."""

def _reeb_space(
    points: npt.ArrayLike,
    tetrahedra: npt.ArrayLike,
    f: npt.ArrayLike,
    g: npt.ArrayLike,
    *,
    catalog: Optional[Catalog] = None,
    simplify: Optional[str] = None,
    sheets: Optional[int] = None,
    segmentation: bool = False,
) -> str:
    """The JSON text behind :func:`reeb_space`."""

def from_meshio(mesh: Any, f: str, g: str) -> Tuple[Any, Any, Any, Any]:
    """(points, tetrahedra, f values, g values) of a meshio.Mesh and two point-data field names."""

def from_mesh_data(mesh: MeshData, f: str, g: str) -> Tuple[Any, Any, Any, Any]:
    """(points, tetrahedra, f values, g values) of what read_mesh returns and two field names."""

def contour_tree(values: npt.ArrayLike, shape: Tuple[int, int, int], *, measure: str = "subtree-height") -> ContourTree:
    """The contour tree of values on a grid of shape (nx, ny, nz) samples, x fastest
    (a C-ordered array of shape (nz, ny, nx), or flat; any other shape is refused),
    Freudenthal-triangulated, with its branch decomposition by ``measure`` and its
    persistence pairs, as ``reebcat contour-tree --grid NXxNYxNZ --json --pairs
    --measure M``. Ctrl-C stops it."""

def read_mesh(path: _StrPath) -> MeshData:
    """Reads a mesh file (.tet, .rsd, .vtk, .vtu, by extension) with the library's readers."""

def freudenthal_box(nx: int, ny: int, nz: int) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.int64]]:
    """(points, tetrahedra) of the Freudenthal triangulation of a box of nx x ny x nz unit cubes."""
