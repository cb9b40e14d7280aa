"""Type stubs of reebcat (the native module reebcat._reebcat and the meshio wrapper)."""

from os import PathLike
from typing import Any, Dict, Optional, Tuple, Union, final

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
    """'edge', 'crossing' or 'vertex'."""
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
        an edge of type k (with pairing '0-3,1-2'; empty for k = 0), as
        ``reebcat lookup``. Empty when nothing matches."""
    def __len__(self) -> int: ...

@final
class Record:
    """One classified neighbourhood of a mesh."""

    kind: str
    """'vertex', 'edge' or 'crossing'."""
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
    """For an interior edge or crossing whose outer fiber reaches the boundary: its canonical marked signature (arcs marked '*'), else None."""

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
    def counts(self) -> dict[Tuple[str, str, str], int]:
        """{(kind with parameters and type, signature, outcome): count}, the rows of the CLI's table."""
    def __len__(self) -> int: ...

@final
class ContourTree:
    """The contour tree of a scalar field on a grid (supernodes and superarcs)."""

    vertices: int
    """Number of samples."""
    nodes: list[int]
    """Vertex id of each supernode, by increasing (perturbed) value."""
    values: list[float]
    """The value at each supernode."""
    kinds: list[str]
    """'min', 'max' or 'saddle' for each supernode."""
    arcs: list[Tuple[int, int, int]]
    """Superarcs (lower node index, upper node index, regular vertices on it)."""
    w_diameter: int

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

def classify(*args: Any, catalog: Optional[Catalog] = None) -> Census:
    """classify(points, tetrahedra, f, g, *, catalog=None) or
    classify(mesh: meshio.Mesh, f_name, g_name, *, catalog=None): the census of
    every singular neighbourhood of a mesh with a bivariate map (``reebcat classify``)."""

def reeb_space(*args: Any, catalog: Optional[Catalog] = None) -> Dict[str, Any]:
    """reeb_space(points, tetrahedra, f, g, *, catalog=None) or
    reeb_space(mesh: meshio.Mesh, f_name, g_name, *, catalog=None): the Reeb space as
    the dict of ``reebcat reeb-space --json``."""

def _reeb_space(
    points: npt.ArrayLike,
    tetrahedra: npt.ArrayLike,
    f: npt.ArrayLike,
    g: npt.ArrayLike,
    *,
    catalog: Optional[Catalog] = None,
) -> str:
    """The JSON text behind :func:`reeb_space`."""

def from_meshio(mesh: Any, f: str, g: str) -> Tuple[Any, Any, Any, Any]:
    """(points, tetrahedra, f values, g values) of a meshio.Mesh and two point-data field names."""

def contour_tree(values: npt.ArrayLike, shape: Tuple[int, int, int]) -> ContourTree:
    """The contour tree of values on a grid of shape (nx, ny, nz) samples, x fastest
    (a C-ordered array of shape (nz, ny, nx), or flat), Freudenthal-triangulated,
    as ``reebcat contour-tree --grid NXxNYxNZ``."""

def read_mesh(path: _StrPath) -> MeshData:
    """Reads a mesh file (.tet, .rsd, .vtk, .vtu, by extension) with the library's readers."""

def freudenthal_box(nx: int, ny: int, nz: int) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.int64]]:
    """(points, tetrahedra) of the Freudenthal triangulation of a box of nx x ny x nz unit cubes."""
