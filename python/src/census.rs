//! `classify` and `_reeb_space`, and the census as plain data: `Record` and
//! `Census` with `to_dict()`, `Census.to_pandas()`, pickling (issue 26 item 3).

use std::collections::BTreeMap;
use std::sync::Arc;

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple};

use reebcat::catalog::lookup::Index;
use reebcat::classify::{classify_arrays, Outcome};

use crate::arrays::{field_len, ndarray, real_values, tetrahedra, vertex_count};
use crate::catalog::Catalog;
use crate::{err, interruptible};

/// One classified neighbourhood of a mesh.
#[pyclass(module = "reebcat", frozen, eq)]
#[derive(Clone, PartialEq)]
pub struct Record {
    /// 'vertex', 'edge' or 'crossing', or a kind meeting the boundary.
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
    /// For a simplex meeting the boundary: its canonical marked signature (arcs
    /// marked '*'), else None.
    #[pyo3(get)]
    boundary_signature: Option<String>,
    /// Read through the `simplex` getter, as a tuple.
    vertices: Vec<u32>,
}

#[pymethods]
impl Record {
    /// A record from its fields (what pickling calls; `Record(**r.to_dict())` is `r`).
    #[new]
    #[pyo3(signature = (kind, name, simplex, params, jacobi_type, signature, outcome, entry, class_id, entries, boundary_signature))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        kind: String,
        name: String,
        simplex: Vec<u32>,
        params: Vec<u32>,
        jacobi_type: String,
        signature: String,
        outcome: String,
        entry: Option<String>,
        class_id: Option<String>,
        entries: Vec<String>,
        boundary_signature: Option<String>,
    ) -> Record {
        Record { kind, name, params, jacobi_type, signature, outcome, entry, class_id, entries, boundary_signature, vertices: simplex }
    }

    /// The simplex as vertex ids: (v,), (a, b), or (a, b, p, q) for the two edges of a crossing.
    #[getter]
    fn simplex<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        PyTuple::new(py, &self.vertices)
    }

    /// The fields as a dict of plain values, JSON-serialisable; `Record(**d)`
    /// rebuilds the record.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (key, value) in self.columns(py)? {
            d.set_item(key, value)?;
        }
        Ok(d)
    }

    /// Pickling: the class and its fields.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let values: Vec<Bound<'py, PyAny>> = slf.get().columns(py)?.into_iter().map(|(_, v)| v).collect();
        Ok((slf.get_type().into_any(), PyTuple::new(py, values)?))
    }

    fn __repr__(&self) -> String {
        format!(
            "Record({:?}, params={:?}, jacobi_type={:?}, signature={:?}, outcome={:?}, entry={:?})",
            self.name, self.params, self.jacobi_type, self.signature, self.outcome, self.entry
        )
    }
}

/// The keys of [`Record::to_dict`], in the order of [`Record::new`]'s arguments.
const RECORD_KEYS: [&str; 11] = [
    "kind", "name", "simplex", "params", "jacobi_type", "signature", "outcome", "entry", "class_id", "entries", "boundary_signature",
];

impl Record {
    /// `(key, value)` in the order of [`RECORD_KEYS`].
    fn columns<'py>(&self, py: Python<'py>) -> PyResult<Vec<(&'static str, Bound<'py, PyAny>)>> {
        let values = [
            self.kind.clone().into_pyobject(py)?.into_any(),
            self.name.clone().into_pyobject(py)?.into_any(),
            PyTuple::new(py, &self.vertices)?.into_any(),
            PyList::new(py, &self.params)?.into_any(),
            self.jacobi_type.clone().into_pyobject(py)?.into_any(),
            self.signature.clone().into_pyobject(py)?.into_any(),
            self.outcome.clone().into_pyobject(py)?.into_any(),
            self.entry.clone().into_pyobject(py)?.into_any(),
            self.class_id.clone().into_pyobject(py)?.into_any(),
            PyList::new(py, &self.entries)?.into_any(),
            self.boundary_signature.clone().into_pyobject(py)?.into_any(),
        ];
        Ok(RECORD_KEYS.into_iter().zip(values).collect())
    }
}

/// The census of a mesh: one record per classified simplex, and the counts of
/// what was not classified.
#[pyclass(module = "reebcat", frozen)]
pub struct Census {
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
    /// A census from its parts (what pickling calls; `Census(**c.to_dict())` is
    /// `c`): records as `Record`s or their dicts, `counts` as rows
    /// `(kind, signature, outcome, count)`.
    #[new]
    fn new(
        records: Vec<Bound<'_, PyAny>>,
        boundary_simplices: u64,
        uncatalogued: u64,
        separated_crossings: u64,
        counts: Vec<(String, String, String, u64)>,
    ) -> PyResult<Census> {
        let records = records
            .into_iter()
            .map(|r| match r.cast::<Record>() {
                Ok(rec) => Ok(rec.get().clone()),
                Err(_) => {
                    let made = r.py().get_type::<Record>().call((), Some(&r.cast_into::<PyDict>()?))?;
                    Ok(made.cast::<Record>()?.get().clone())
                }
            })
            .collect::<PyResult<Vec<_>>>()?;
        let table = counts.into_iter().map(|(k, s, o, n)| ((k, s, o), n)).collect();
        Ok(Census { records, boundary_simplices, uncatalogued, separated_crossings, table })
    }

    /// The census table: {(kind with parameters and type, signature, outcome): count},
    /// the rows `reebcat classify` prints.
    fn counts(&self) -> BTreeMap<(String, String, String), u64> {
        self.table.clone()
    }

    /// The census as a dict of plain values, JSON-serialisable: `records` (each
    /// `Record.to_dict()`), the three totals, and `counts` as rows
    /// `[kind, signature, outcome, count]`.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        let records = self.records.iter().map(|r| r.to_dict(py)).collect::<PyResult<Vec<_>>>()?;
        d.set_item("records", records)?;
        d.set_item("boundary_simplices", self.boundary_simplices)?;
        d.set_item("uncatalogued", self.uncatalogued)?;
        d.set_item("separated_crossings", self.separated_crossings)?;
        d.set_item("counts", self.rows())?;
        Ok(d)
    }

    /// The records as a `pandas.DataFrame`, one row per record, the columns those
    /// of `Record.to_dict()` (needs pandas).
    fn to_pandas<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let pandas = py.import("pandas")?;
        let columns = PyDict::new(py);
        for (i, key) in RECORD_KEYS.iter().enumerate() {
            let values = self.records.iter().map(|r| Ok(r.columns(py)?.swap_remove(i).1)).collect::<PyResult<Vec<_>>>()?;
            columns.set_item(key, values)?;
        }
        let kwargs = PyDict::new(py);
        kwargs.set_item("columns", RECORD_KEYS.to_vec())?;
        pandas.call_method("DataFrame", (columns,), Some(&kwargs))
    }

    /// Pickling: the class and its parts.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let c = slf.get();
        let args = (c.records.clone(), c.boundary_simplices, c.uncatalogued, c.separated_crossings, c.rows()).into_pyobject(py)?;
        Ok((slf.get_type().into_any(), args))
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

impl Census {
    /// The table as rows `(kind, signature, outcome, count)`.
    fn rows(&self) -> Vec<(String, String, String, u64)> {
        self.table.iter().map(|((k, s, o), n)| (k.clone(), s.clone(), o.clone(), *n)).collect()
    }
}

/// The classify outcome as record fields: (outcome, entry, class id, entries).
fn outcome_fields(o: &Outcome, index: Option<&Index>) -> PyResult<(String, Option<String>, Option<String>, Vec<String>)> {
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
/// (m, 4) array of integer vertex ids, `f` and `g` are the map's components, one
/// real value per vertex. Without a catalogue every outcome is 'unchecked'.
/// Ctrl-C stops it (KeyboardInterrupt).
#[pyfunction]
#[pyo3(signature = (points, tetrahedra, f, g, *, catalog=None))]
pub fn classify(
    py: Python<'_>,
    points: &Bound<'_, PyAny>,
    tetrahedra: &Bound<'_, PyAny>,
    f: &Bound<'_, PyAny>,
    g: &Bound<'_, PyAny>,
    catalog: Option<&Catalog>,
) -> PyResult<Census> {
    let MeshArgs { n_vertices, tets, f, g, index } = mesh_args(points, tetrahedra, f, g, catalog)?;
    let ix = index.clone();
    let census = interruptible(py, move |cancel| classify_arrays(n_vertices, &tets, &f, &g, ix.as_deref(), cancel))?;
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

/// _reeb_space(points, tetrahedra, f, g, *, catalog=None, simplify=None, sheets=None, segmentation=False) -> str
///
/// The Reeb space of the map as the JSON text of `reebcat reeb-space --json`
/// without its `catalogue` and `ties_broken_symbolically` keys (the Python layer
/// parses it); the arrays as for `classify`. With `simplify` (`"area:0.01"`) or
/// `sheets` (keep N), the simplified Reeb space with its `simplification`, as
/// `reeb-space --simplify` / `--sheets` (THEORY §9.4); that needs the catalogue.
/// With `segmentation` (or the volume measure) `points` must be the vertices'
/// positions, an (n, 3) array: the sheets get their exact volumes and the JSON
/// its `segmentation`, plus `tet_sheet` (per tetrahedron its sheet, `-1` cut into
/// pieces or without a sheet, `-2` flat) as `reeb-space --segmentation`.
/// Ctrl-C stops it.
#[pyfunction]
#[pyo3(signature = (points, tetrahedra, f, g, *, catalog=None, simplify=None, sheets=None, segmentation=false))]
#[allow(clippy::too_many_arguments)]
pub fn _reeb_space(
    py: Python<'_>,
    points: &Bound<'_, PyAny>,
    tetrahedra: &Bound<'_, PyAny>,
    f: &Bound<'_, PyAny>,
    g: &Bound<'_, PyAny>,
    catalog: Option<&Catalog>,
    simplify: Option<&str>,
    sheets: Option<usize>,
    segmentation: bool,
) -> PyResult<String> {
    use reebcat::reeb_space::simplify::{simplification_json, Goal, Measure};
    let goal = match (simplify, sheets) {
        (Some(_), Some(_)) => return Err(err(reebcat::Error::Input("give simplify or sheets, not both".into()))),
        (Some(t), None) => Some(Goal::parse(t).map_err(err)?),
        (None, Some(n)) => Some(Goal::Keep { measure: Measure::Area, sheets: n }),
        (None, None) => None,
    };
    if goal.is_some() && catalog.is_none() {
        return Err(err(reebcat::Error::Input("simplifying needs the catalogue: its transitions decide every removal (catalog=Catalog.load(...))".into())));
    }
    let segment = segmentation || goal.as_ref().is_some_and(|g| g.measure() == Measure::Volume);
    let MeshArgs { n_vertices, tets, f, g, index } = mesh_args(points, tetrahedra, f, g, catalog)?;
    let positions = if segment { Some(crate::arrays::positions(points, n_vertices)?) } else { None };
    interruptible(py, move |cancel| {
        let rs = reebcat::reeb_space::reeb_space_arrays(n_vertices, &tets, &f, &g, positions.as_deref(), index.as_deref(), cancel)?;
        let with_labels = |out: &reebcat::reeb_space::ReebSpace, mut v: serde_json::Value| {
            if let Some(seg) = &out.segmentation {
                use reebcat::reeb_space::segmentation::TetLabel;
                let labels: Vec<i64> = seg
                    .tets
                    .iter()
                    .map(|l| match l {
                        TetLabel::Sheet(s) => i64::from(*s),
                        TetLabel::Flat => -2,
                        _ => -1,
                    })
                    .collect();
                v["segmentation"]["tet_sheet"] = serde_json::json!(labels);
            }
            v
        };
        match (goal, index.as_deref()) {
            (Some(goal), Some(cat)) => {
                let s = reebcat::reeb_space::simplify::simplify(&rs, cat, &goal)?;
                let mut v = with_labels(&s.reeb, reebcat::reeb_space::to_json(&s.reeb));
                v["simplification"] = simplification_json(&s, &rs);
                Ok(v.to_string())
            }
            _ => Ok(with_labels(&rs, reebcat::reeb_space::to_json(&rs)).to_string()),
        }
    })
}

/// The arguments of `classify` and `_reeb_space` as the library takes them.
struct MeshArgs {
    n_vertices: usize,
    tets: Vec<[i64; 4]>,
    f: Vec<f64>,
    g: Vec<f64>,
    index: Option<Arc<Index>>,
}

/// The arrays checked and copied: the fields' lengths first, then the
/// tetrahedra's shape and count, then dtypes ([`crate::arrays`]).
fn mesh_args(
    points: &Bound<'_, PyAny>,
    tetrahedra_arg: &Bound<'_, PyAny>,
    f: &Bound<'_, PyAny>,
    g: &Bound<'_, PyAny>,
    catalog: Option<&Catalog>,
) -> PyResult<MeshArgs> {
    let n_vertices = vertex_count(points)?;
    let (fa, ga) = (ndarray(f, "f")?, ndarray(g, "g")?);
    let lengths = [("f", field_len(&fa, "field 'f'")?), ("g", field_len(&ga, "field 'g'")?)];
    // Lengths before any copy: a broadcast view of 2³¹ values costs nothing until
    // it is copied (issue 27, item 1).
    reebcat::classify::check_field_lengths(n_vertices, lengths).map_err(err)?;
    let tets = tetrahedra(tetrahedra_arg, n_vertices)?;
    let vertex = |i: usize| format!("vertex {i}");
    let f = real_values(&fa, "mesh: field 'f'", &vertex)?;
    let g = real_values(&ga, "mesh: field 'g'", &vertex)?;
    Ok(MeshArgs { n_vertices, tets, f, g, index: catalog.map(|c| Arc::clone(&c.index)) })
}
