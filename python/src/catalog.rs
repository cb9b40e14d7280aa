//! `Catalog` and `Entry`: a catalogue file and its entries as plain data
//! (`to_dict()`, hashable, picklable; issue 26 item 3).

use std::path::PathBuf;
use std::sync::Arc;

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

use reebcat::catalog::lookup::Index;

use crate::{err, input, interruptible};

/// One catalogue entry: a class of local Reeb space neighbourhood at one site.
#[pyclass(module = "reebcat", frozen, get_all, eq, hash)]
#[derive(Clone, PartialEq, Eq, Hash)]
pub struct Entry {
    /// Stable id, e.g. 'V6-3c6e4a7ead'.
    id: String,
    /// Readable name in the thesis's style.
    name: String,
    /// The kind: 'edge', 'crossing', 'vertex', or a kind meeting the boundary.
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
    /// An entry from its fields (what pickling calls; `Entry(**e.to_dict())` is `e`).
    #[new]
    #[allow(clippy::too_many_arguments)]
    fn new(
        id: String,
        name: String,
        kind: String,
        params: Vec<u32>,
        jacobi_type: String,
        sheets: Vec<u32>,
        orientable: bool,
        multiplicity: (u64, u64),
        class_id: String,
        equivalent_to: Option<String>,
        signature: String,
        representative: (String, String, Vec<(u8, u8)>),
    ) -> Entry {
        Entry { id, name, kind, params, jacobi_type, sheets, orientable, multiplicity, class_id, equivalent_to, signature, representative }
    }

    fn __repr__(&self) -> String {
        format!(
            "Entry(id={:?}, name={:?}, kind={:?}, params={:?}, signature={:?})",
            self.id, self.name, self.kind, self.params, self.signature
        )
    }

    /// The fields as a dict of plain values (str, int, bool, None, lists and
    /// tuples), JSON-serialisable; `Entry(**d)` rebuilds the entry.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        d.set_item("id", &self.id)?;
        d.set_item("name", &self.name)?;
        d.set_item("kind", &self.kind)?;
        d.set_item("params", &self.params)?;
        d.set_item("jacobi_type", &self.jacobi_type)?;
        d.set_item("sheets", &self.sheets)?;
        d.set_item("orientable", self.orientable)?;
        d.set_item("multiplicity", self.multiplicity)?;
        d.set_item("class_id", &self.class_id)?;
        d.set_item("equivalent_to", &self.equivalent_to)?;
        d.set_item("signature", &self.signature)?;
        d.set_item("representative", &self.representative)?;
        Ok(d)
    }

    /// Pickling: the class and its fields.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let e = slf.get();
        let args = (
            &e.id,
            &e.name,
            &e.kind,
            &e.params,
            &e.jacobi_type,
            &e.sheets,
            e.orientable,
            e.multiplicity,
            &e.class_id,
            &e.equivalent_to,
            &e.signature,
            &e.representative,
        )
            .into_pyobject(py)?;
        Ok((slf.get_type().into_any(), args))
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
                e.representative.pairing.iter().map(|p| (p[0], p[1])).collect(),
            ),
        }
    }
}

/// A catalogue with its lookup index: the split form (a folder with
/// manifest.json, read through its index), or a single file (JSON or binary).
#[pyclass(module = "reebcat", frozen)]
pub struct Catalog {
    pub index: Arc<Index>,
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
    /// source tree the module was built from). Ctrl-C returns at once (the load,
    /// which polls nothing, finishes on its worker thread and is dropped).
    #[staticmethod]
    #[pyo3(signature = (path=None))]
    fn load(py: Python<'_>, path: Option<PathBuf>) -> PyResult<Catalog> {
        let path = reebcat::catalog::locate::find(path.as_deref()).map_err(err)?;
        let shown = path.display().to_string();
        let index = interruptible(py, move |_| Index::load(&path))?;
        Ok(Catalog { index: Arc::new(index), path: shown })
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
    /// shard (the published one has 697,158 entries; Ctrl-C returns at once);
    /// `entry` and `lookup` read only what they need.
    #[getter]
    fn entries(&self, py: Python<'_>) -> PyResult<Vec<Entry>> {
        let ix = Arc::clone(&self.index);
        interruptible(py, move |_| Ok(ix.entries()?.into_iter().map(Entry::from).collect()))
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
    /// or `edge` (the type k) with `pairing` ('0-3,1-2'; empty for k = 0; none:
    /// every entry of type k). Beyond the file's edge degree the edge-class
    /// theorem answers, as in the CLI. Returns the matching entries in catalogue
    /// order (empty when none).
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
