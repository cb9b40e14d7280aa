//! `reebcat._reebcat`: the native module of the Python package `reebcat`.
//!
//! Bindings only: every function converts its arguments, calls the library, and
//! converts the result into plain Python objects (frozen classes with read-only
//! attributes, lists, tuples, NumPy arrays). Library errors become
//! `reebcat.ReebcatError` with the library's message verbatim (the CLI prints the
//! same message after `error: `). Long computations release the GIL.
//!
//! The documentation users read is in `reebcat/__init__.pyi` and the docstrings
//! below; the meshio conversion is the only pure-Python part (`reebcat/__init__.py`).

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::sync::Arc;

use numpy::{
    AllowTypeChange, PyArray1, PyArray2, PyArrayLike1, PyArrayLike2, PyArrayLikeDyn,
    PyUntypedArrayMethods,
};
use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

use reebcat::catalog::lookup::Index;
use reebcat::classify::{classify_arrays, Outcome};
use reebcat::scalar::grid::check_samples;
use reebcat::scalar::{contour_tree as scalar_contour_tree, w_diameter, Grid};

create_exception!(
    reebcat,
    ReebcatError,
    PyValueError,
    "An error reported by the reebcat library, with its message verbatim (the CLI prints the same message after 'error: ')."
);

/// The library's error as a Python exception.
fn err(e: reebcat::Error) -> PyErr {
    ReebcatError::new_err(e.to_string())
}

/// An error of the binding's own argument checks.
fn input(msg: String) -> PyErr {
    ReebcatError::new_err(msg)
}

/// One catalogue entry: a class of local Reeb space neighbourhood at one site.
#[pyclass(module = "reebcat", frozen, get_all, eq)]
#[derive(Clone, PartialEq)]
struct Entry {
    /// Stable id, e.g. 'V6-3c6e4a7ead'.
    id: String,
    /// Readable name in the thesis's style.
    name: String,
    /// 'edge', 'crossing' or 'vertex'.
    kind: String,
    /// [k] for an edge, [k, m] for a crossing, [n] for a vertex.
    params: Vec<u32>,
    /// Vertex Jacobi type, e.g. '(0,2)'; for edges and crossings the labels.
    jacobi_type: String,
    /// Component counts per region of the walk, R0, J0, R1, J1, ...
    sheets: Vec<u32>,
    /// Whether some orientable outer pairing realises it.
    orientable: bool,
    /// (orientable, non-orientable) raw configurations giving the class.
    multiplicity: (u64, u64),
    /// Id of the degree-independent class (equal signature graphs share it).
    class_id: String,
    /// For a vertex entry that is a point on a Jacobi edge: the edge entry's id.
    equivalent_to: Option<String>,
    /// Canonical signature graph as text, e.g. 'R[0-1] J0:2@0 R[0-0,1-0] J2:1'.
    signature: String,
    /// A representative input: (domain, DTP, outer pairing as pairs of exit points).
    representative: (String, String, Vec<(u8, u8)>),
}

#[pymethods]
impl Entry {
    fn __repr__(&self) -> String {
        format!(
            "Entry(id={:?}, name={:?}, kind={:?}, params={:?}, signature={:?})",
            self.id, self.name, self.kind, self.params, self.signature
        )
    }
}

impl From<&reebcat::catalog::Entry> for Entry {
    fn from(e: &reebcat::catalog::Entry) -> Entry {
        Entry {
            id: e.id.clone(),
            name: e.name.clone(),
            kind: e.kind.as_str().to_string(),
            params: e.site().params(),
            jacobi_type: e.jacobi_type.clone(),
            sheets: e.sheets.clone(),
            orientable: e.orientable,
            multiplicity: (e.multiplicity.orientable, e.multiplicity.non_orientable),
            class_id: e.class.clone(),
            equivalent_to: e.equivalent_to.clone(),
            signature: e.signature.text.clone(),
            representative: (
                e.representative.domain.clone(),
                e.representative.dtp.clone(),
                e.representative
                    .pairing
                    .iter()
                    .map(|p| (p[0], p[1]))
                    .collect(),
            ),
        }
    }
}

/// A catalogue with its lookup index: the split form (a folder with
/// manifest.json, read through its index), or a single file (JSON or binary).
#[pyclass(module = "reebcat", frozen)]
struct Catalog {
    index: Arc<Index>,
    path: String,
}

#[pymethods]
impl Catalog {
    /// Opens a catalogue with all the library's checks: a split catalogue's folder
    /// (or manifest), answered through its index (the published catalog/v2/split
    /// after `reebcat catalog index catalog/v2/split`; without an index each shard
    /// a query needs is loaded whole), or a single file (JSON or binary), loaded
    /// whole. Without a path, the default catalogue of the CLI: $REEBCAT_CATALOG,
    /// else the published one (the user's data folder, the working directory, the
    /// source tree the module was built from).
    #[staticmethod]
    #[pyo3(signature = (path=None))]
    fn load(py: Python<'_>, path: Option<PathBuf>) -> PyResult<Catalog> {
        let path = reebcat::catalog::locate::find(path.as_deref()).map_err(err)?;
        let index = py.detach(|| Index::load(&path)).map_err(err)?;
        Ok(Catalog {
            index: Arc::new(index),
            path: path.display().to_string(),
        })
    }

    /// The file or folder it was loaded from.
    #[getter]
    fn path(&self) -> &str {
        &self.path
    }

    /// The schema version of the file.
    #[getter]
    fn schema_version(&self) -> u32 {
        self.index.header().schema_version
    }

    /// The enumeration bounds: {'vertex_degree', 'edge_degree', 'crossing_type'}.
    #[getter]
    fn bounds<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let b = self.index.bounds();
        let d = PyDict::new(py);
        d.set_item("vertex_degree", b.vertex_degree)?;
        d.set_item("edge_degree", b.edge_degree)?;
        d.set_item("crossing_type", b.crossing_type)?;
        Ok(d)
    }

    /// Every entry, in catalogue order. Of a split catalogue this reads every
    /// shard (the published one has 697,158 entries); `entry` and `lookup` read
    /// only what they need.
    #[getter]
    fn entries(&self, py: Python<'_>) -> PyResult<Vec<Entry>> {
        let ix = &self.index;
        py.detach(|| ix.entries().map(|v| v.into_iter().map(Entry::from).collect())).map_err(err)
    }

    /// The entry with this id, or None.
    fn entry(&self, id: &str) -> PyResult<Option<Entry>> {
        Ok(self.index.entry(id).map_err(err)?.map(Entry::from))
    }

    fn __len__(&self) -> usize {
        self.index.len() as usize
    }

    fn __repr__(&self) -> String {
        format!("Catalog({:?}, {} entries)", self.path, self.index.len())
    }

    /// The entries of a signature graph, a vertex star or an edge (as
    /// `reebcat lookup`): give `signature` (text), or `vertex` (link sphere as
    /// triangles 'a b c;...' or a sphere code 'n:...') with `dtp` and `pairing`,
    /// or `edge` (the type k) with `pairing` ('0-3,1-2'; empty for k = 0).
    /// Returns the matching entries in catalogue order (empty when none).
    #[pyo3(signature = (signature=None, *, vertex=None, dtp=None, pairing=None, edge=None))]
    fn lookup(
        &self,
        signature: Option<&str>,
        vertex: Option<&str>,
        dtp: Option<&str>,
        pairing: Option<&str>,
        edge: Option<u32>,
    ) -> PyResult<Vec<Entry>> {
        let ix = &self.index;
        if let (None, None, Some(k)) = (signature, vertex, edge) {
            // Beyond the file's edge degree the edge-class theorem answers, as in the CLI.
            return Ok(ix.edge_entries(k, pairing).map_err(err)?.iter().map(Entry::from).collect());
        }
        let found = match (signature, vertex, edge) {
            (Some(t), None, None) => ix.by_text(t),
            (None, Some(v), None) => {
                let (Some(d), Some(p)) = (dtp, pairing) else {
                    return Err(input("lookup: a vertex needs dtp and pairing".into()));
                };
                ix.by_vertex(v, d, p)
            }
            _ => {
                return Err(input(
                    "lookup: give one of signature, vertex (with dtp and pairing) or edge (with pairing)".into(),
                ))
            }
        }
        .map_err(err)?;
        Ok(found.into_iter().map(Entry::from).collect())
    }
}

/// One classified neighbourhood of a mesh.
#[pyclass(module = "reebcat", frozen)]
#[derive(Clone)]
struct Record {
    /// 'vertex', 'edge' or 'crossing'.
    #[pyo3(get)]
    kind: String,
    /// The simplex as text, as in the CLI: 'vertex 12', 'edge 3-7', 'crossing 3-7 x 1-9'.
    #[pyo3(get)]
    name: String,
    /// Vertex degree [n], edge type [k], or crossing types [k, m].
    #[pyo3(get)]
    params: Vec<u32>,
    /// The vertex Jacobi type, or the labels.
    #[pyo3(get)]
    jacobi_type: String,
    /// Canonical signature text ('' when the outer fiber reaches the boundary).
    #[pyo3(get)]
    signature: String,
    /// 'found', 'known_class', 'new', 'missing', 'unchecked' or 'uncatalogued'.
    #[pyo3(get)]
    outcome: String,
    /// The catalogue entry's id when found, else None.
    #[pyo3(get)]
    entry: Option<String>,
    /// The class id: of the entry found, or of the known class beyond the bounds.
    #[pyo3(get)]
    class_id: Option<String>,
    /// The entries of the class: [entry] when found, those at other sites for a known class.
    #[pyo3(get)]
    entries: Vec<String>,
    /// For an interior edge or crossing whose outer fiber reaches the boundary: its
    /// canonical marked signature (arcs marked '*'), else None.
    #[pyo3(get)]
    boundary_signature: Option<String>,
    /// Read through the `simplex` getter, as a tuple.
    vertices: Vec<u32>,
}

#[pymethods]
impl Record {
    /// The simplex as vertex ids: (v,), (a, b), or (a, b, p, q) for the two edges of a crossing.
    #[getter]
    fn simplex<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        PyTuple::new(py, &self.vertices)
    }

    fn __repr__(&self) -> String {
        format!(
            "Record({:?}, params={:?}, jacobi_type={:?}, signature={:?}, outcome={:?}, entry={:?})",
            self.name, self.params, self.jacobi_type, self.signature, self.outcome, self.entry
        )
    }
}

/// The census of a mesh: one record per classified simplex, and the counts of
/// what was not classified.
#[pyclass(module = "reebcat", frozen)]
struct Census {
    /// Vertices (increasing), then edges, then crossings, as in the CLI's JSON.
    #[pyo3(get)]
    records: Vec<Record>,
    /// Vertices and edges of the boundary (all examined; the singular ones are records).
    #[pyo3(get)]
    boundary_simplices: u64,
    /// Records of kinds without catalogue entries yet (outcome 'uncatalogued').
    #[pyo3(get)]
    uncatalogued: u64,
    /// Crossings whose two singular fibers are separate Reeb space points.
    #[pyo3(get)]
    separated_crossings: u64,
    /// Read through the `counts()` method.
    table: BTreeMap<(String, String, String), u64>,
}

#[pymethods]
impl Census {
    /// The census table: {(kind with parameters and type, signature, outcome): count},
    /// the rows `reebcat classify` prints.
    fn counts(&self) -> BTreeMap<(String, String, String), u64> {
        self.table.clone()
    }

    fn __len__(&self) -> usize {
        self.records.len()
    }

    fn __repr__(&self) -> String {
        format!(
            "Census({} records, {} boundary simplices, {} uncatalogued, {} separated crossings)",
            self.records.len(),
            self.boundary_simplices,
            self.uncatalogued,
            self.separated_crossings
        )
    }
}

/// The classify outcome as record fields: (outcome, entry, class id, entries).
fn outcome_fields(
    o: &Outcome,
    index: Option<&Index>,
) -> PyResult<(String, Option<String>, Option<String>, Vec<String>)> {
    let (entry, class, entries) = match o {
        Outcome::Found(id) => {
            let class = match index {
                Some(ix) => ix.entry(id).map_err(err)?.map(|e| e.class.clone()),
                None => None,
            };
            (Some(id.clone()), class, vec![id.clone()])
        }
        Outcome::KnownClass { class, entries } => (None, Some(class.clone()), entries.clone()),
        _ => (None, None, Vec::new()),
    };
    Ok((o.name().to_string(), entry, class, entries))
}

/// classify(points, tetrahedra, f, g, *, catalog=None) -> Census
///
/// The census of every singular neighbourhood of a mesh (as `reebcat classify`):
/// `points` has one row per vertex (only its length is used), `tetrahedra` is an
/// (m, 4) integer array of vertex ids, `f` and `g` are the map's components, one
/// value per vertex. Without a catalogue every outcome is 'unchecked'.
#[pyfunction]
#[pyo3(signature = (points, tetrahedra, f, g, *, catalog=None))]
fn classify(
    py: Python<'_>,
    points: PyArrayLikeDyn<'_, f64, AllowTypeChange>,
    tetrahedra: PyArrayLike2<'_, i64, AllowTypeChange>,
    f: PyArrayLike1<'_, f64, AllowTypeChange>,
    g: PyArrayLike1<'_, f64, AllowTypeChange>,
    catalog: Option<&Catalog>,
) -> PyResult<Census> {
    let MeshArgs { n_vertices, tets, f, g, index } = mesh_args(&points, &tetrahedra, &f, &g, catalog)?;
    let census = py
        .detach(|| classify_arrays(n_vertices, &tets, &f, &g, index.as_deref()))
        .map_err(err)?;
    let records = census
        .items
        .iter()
        .map(|it| {
            let (outcome, entry, class_id, entries) = outcome_fields(&it.outcome, index.as_deref())?;
            Ok(Record {
                kind: it.kind.as_str().to_string(),
                name: it.simplex.clone(),
                params: it.params.clone(),
                jacobi_type: it.jacobi_type.clone(),
                signature: it.signature.clone(),
                outcome,
                entry,
                class_id,
                entries,
                boundary_signature: it.boundary_signature.clone(),
                vertices: it.vertices.clone(),
            })
        })
        .collect::<PyResult<Vec<_>>>()?;
    Ok(Census {
        records,
        boundary_simplices: census.boundary_simplices,
        uncatalogued: census.totals().uncatalogued,
        separated_crossings: census.separated_crossings,
        table: census.counts(),
    })
}

/// _reeb_space(points, tetrahedra, f, g, *, catalog=None) -> str
///
/// The Reeb space of the map as the JSON text of `reebcat reeb-space --json`
/// without its `catalogue` and `ties_broken_symbolically` keys (the Python layer
/// parses it); the arrays as for `classify`.
#[pyfunction]
#[pyo3(signature = (points, tetrahedra, f, g, *, catalog=None))]
fn _reeb_space(
    py: Python<'_>,
    points: PyArrayLikeDyn<'_, f64, AllowTypeChange>,
    tetrahedra: PyArrayLike2<'_, i64, AllowTypeChange>,
    f: PyArrayLike1<'_, f64, AllowTypeChange>,
    g: PyArrayLike1<'_, f64, AllowTypeChange>,
    catalog: Option<&Catalog>,
) -> PyResult<String> {
    let MeshArgs { n_vertices, tets, f, g, index } = mesh_args(&points, &tetrahedra, &f, &g, catalog)?;
    let rs = py
        .detach(|| reebcat::reeb_space::reeb_space_arrays(n_vertices, &tets, &f, &g, index.as_deref()))
        .map_err(err)?;
    Ok(reebcat::reeb_space::to_json(&rs).to_string())
}

/// The arguments of `classify` and `_reeb_space` as the library takes them.
struct MeshArgs {
    n_vertices: usize,
    tets: Vec<[i64; 4]>,
    f: Vec<f64>,
    g: Vec<f64>,
    index: Option<Arc<Index>>,
}

fn mesh_args(
    points: &PyArrayLikeDyn<'_, f64, AllowTypeChange>,
    tetrahedra: &PyArrayLike2<'_, i64, AllowTypeChange>,
    f: &PyArrayLike1<'_, f64, AllowTypeChange>,
    g: &PyArrayLike1<'_, f64, AllowTypeChange>,
    catalog: Option<&Catalog>,
) -> PyResult<MeshArgs> {
    let (n_vertices, tets) = mesh_arrays(points, tetrahedra, [("f", f.len()), ("g", g.len())])?;
    let index = catalog.map(|c| Arc::clone(&c.index));
    Ok(MeshArgs { n_vertices, tets, f: f.as_array().to_vec(), g: g.as_array().to_vec(), index })
}

/// The vertex count and tetrahedra of `classify`'s and `_reeb_space`'s arrays,
/// the fields' lengths (`(name, length)`) checked first.
fn mesh_arrays(
    points: &PyArrayLikeDyn<'_, f64, AllowTypeChange>,
    tetrahedra: &PyArrayLike2<'_, i64, AllowTypeChange>,
    fields: [(&str, usize); 2],
) -> PyResult<(usize, Vec<[i64; 4]>)> {
    let n_vertices = *points
        .shape()
        .first()
        .ok_or_else(|| input("points: expected an array with one row per vertex".into()))?;
    // Lengths before any copy: a broadcast view of 2³¹ values costs nothing until
    // it is copied (issue 27, item 1).
    reebcat::classify::check_field_lengths(n_vertices, fields).map_err(err)?;
    let shape = tetrahedra.shape();
    if shape[1] != 4 {
        return Err(input(format!(
            "tetrahedra: expected an array of shape (m, 4), got ({}, {})",
            shape[0], shape[1]
        )));
    }
    let tets = tetrahedra.as_array().rows().into_iter().map(|r| [r[0], r[1], r[2], r[3]]).collect();
    Ok((n_vertices, tets))
}

/// The contour tree of a scalar field on a regular grid (unaugmented: its supernodes and superarcs).
#[pyclass(module = "reebcat", frozen, get_all)]
struct ContourTree {
    /// Number of samples.
    vertices: usize,
    /// Vertex id of each supernode, by increasing (perturbed) value.
    nodes: Vec<u32>,
    /// The value at each supernode.
    values: Vec<f64>,
    /// 'min', 'max' or 'saddle' for each supernode.
    kinds: Vec<String>,
    /// Superarcs (lower node index, upper node index, regular vertices on it).
    arcs: Vec<(u32, u32, u32)>,
    /// The W-diameter of the tree.
    w_diameter: usize,
}

#[pymethods]
impl ContourTree {
    fn __repr__(&self) -> String {
        format!(
            "ContourTree({} vertices, {} nodes, {} arcs, w_diameter={})",
            self.vertices,
            self.nodes.len(),
            self.arcs.len(),
            self.w_diameter
        )
    }
}

/// contour_tree(values, shape) -> ContourTree
///
/// The contour tree of `values` sampled on a grid of `shape = (nx, ny, nz)`
/// samples, x fastest (a C-ordered array of shape (nz, ny, nx), or flat),
/// triangulated by the six Freudenthal tetrahedra of each cube, as
/// `reebcat contour-tree --grid NXxNYxNZ`.
#[pyfunction]
fn contour_tree(
    py: Python<'_>,
    values: PyArrayLikeDyn<'_, f64, AllowTypeChange>,
    shape: (usize, usize, usize),
) -> PyResult<ContourTree> {
    let grid = Grid::new(shape.0, shape.1, shape.2).map_err(err)?;
    reebcat::scalar::contour_tree::check_values_len(values.len(), grid.n_vertices()).map_err(err)?;
    let values: Vec<f64> = values.as_array().iter().copied().collect();
    check_samples(&values, grid, "values").map_err(err)?;
    let (ct, st, wd) = py
        .detach(|| {
            let ct = scalar_contour_tree(&grid, &values)?;
            let st = ct.supertree();
            let wd = w_diameter(&st);
            Ok::<_, reebcat::Error>((ct, st, wd))
        })
        .map_err(err)?;
    Ok(ContourTree {
        vertices: ct.n_vertices(),
        values: st.nodes.iter().map(|&v| ct.values[v as usize]).collect(),
        kinds: st
            .nodes
            .iter()
            .map(|&v| ct.kind(v).as_str().to_string())
            .collect(),
        arcs: st.arcs.iter().map(|a| (a.lo, a.hi, a.n_regular)).collect(),
        nodes: st.nodes,
        w_diameter: wd,
    })
}

/// A mesh read from a file: name, points (or None), tetrahedra, point-data fields.
#[pyclass(module = "reebcat", frozen)]
struct MeshData {
    data: reebcat::io::MeshData,
}

#[pymethods]
impl MeshData {
    /// The mesh's name (from the file header, or the file name).
    #[getter]
    fn name(&self) -> &str {
        &self.data.name
    }

    /// Vertex positions as an (n, 3) float array, or None when the format has none (.tet).
    #[getter]
    fn points<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyArray2<f64>>>> {
        let Some(p) = &self.data.positions else {
            return Ok(None);
        };
        let rows: Vec<Vec<f64>> = p.iter().map(|x| x.to_vec()).collect();
        Ok(Some(
            PyArray2::from_vec2(py, &rows).map_err(|e| input(e.to_string()))?,
        ))
    }

    /// Number of vertices.
    #[getter]
    fn n_vertices(&self) -> usize {
        self.data.complex.n_vertices()
    }

    /// The tetrahedra as an (m, 4) int64 array of vertex ids.
    #[getter]
    fn tetrahedra<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<i64>>> {
        let rows: Vec<Vec<i64>> = self
            .data
            .complex
            .tets()
            .iter()
            .map(|t| t.iter().map(|&v| i64::from(v)).collect())
            .collect();
        if rows.is_empty() {
            return Ok(PyArray2::zeros(py, [0, 4], false));
        }
        PyArray2::from_vec2(py, &rows).map_err(|e| input(e.to_string()))
    }

    /// Point-data fields: {name: float array with one value per vertex}, in file order.
    #[getter]
    fn fields<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (name, v) in &self.data.fields {
            d.set_item(name, PyArray1::from_slice(py, v))?;
        }
        Ok(d)
    }

    fn __repr__(&self) -> String {
        format!(
            "MeshData({:?}, {} vertices, {} tetrahedra)",
            self.data.name,
            self.data.complex.n_vertices(),
            self.data.complex.n_tets()
        )
    }
}

/// read_mesh(path) -> MeshData
///
/// Reads a mesh file (.tet, .rsd, .vtk, .vtu, by extension) with the library's
/// readers and checks, as every subcommand of the CLI does.
#[pyfunction]
fn read_mesh(py: Python<'_>, path: PathBuf) -> PyResult<MeshData> {
    let data = py.detach(|| reebcat::io::read_mesh(&path)).map_err(err)?;
    Ok(MeshData { data })
}

/// freudenthal_box(nx, ny, nz) -> (points, tetrahedra)
///
/// The Freudenthal (Kuhn) triangulation of a box of nx x ny x nz unit cubes, six
/// tetrahedra per cube around its diagonal (0,0,0)-(1,1,1) (a 3-ball, so it has
/// boundary): points as an ((nx+1)(ny+1)(nz+1), 3) float array, vertex (i, j, k)
/// at index i + (nx+1)(j + (ny+1)k) and position (i, j, k); tetrahedra as an
/// (m, 4) int64 array.
#[pyfunction]
fn freudenthal_box<'py>(
    py: Python<'py>,
    nx: usize,
    ny: usize,
    nz: usize,
) -> PyResult<(Bound<'py, PyArray2<f64>>, Bound<'py, PyArray2<i64>>)> {
    let raw = reebcat::generate::freudenthal_box(nx, ny, nz).map_err(err)?;
    let positions = raw.positions.unwrap_or_default();
    let points: Vec<Vec<f64>> = positions.iter().map(|p| p.to_vec()).collect();
    let tets: Vec<Vec<i64>> = raw
        .tets
        .iter()
        .map(|t| t.iter().map(|&v| i64::from(v)).collect())
        .collect();
    Ok((
        PyArray2::from_vec2(py, &points).map_err(|e| input(e.to_string()))?,
        PyArray2::from_vec2(py, &tets).map_err(|e| input(e.to_string()))?,
    ))
}

/// The native module; `reebcat/__init__.py` re-exports it.
#[pymodule]
fn _reebcat(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("ReebcatError", m.py().get_type::<ReebcatError>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_class::<Catalog>()?;
    m.add_class::<Entry>()?;
    m.add_class::<Census>()?;
    m.add_class::<Record>()?;
    m.add_class::<ContourTree>()?;
    m.add_class::<MeshData>()?;
    m.add_function(wrap_pyfunction!(classify, m)?)?;
    m.add_function(wrap_pyfunction!(_reeb_space, m)?)?;
    m.add_function(wrap_pyfunction!(contour_tree, m)?)?;
    m.add_function(wrap_pyfunction!(read_mesh, m)?)?;
    m.add_function(wrap_pyfunction!(freudenthal_box, m)?)?;
    Ok(())
}
