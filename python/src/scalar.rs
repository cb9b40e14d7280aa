//! `contour_tree`: the contour tree of a field on a grid, with its branch
//! decomposition and persistence pairs as NumPy arrays (issue 26 item 3), as
//! `reebcat contour-tree --grid NXxNYxNZ --json --pairs --measure M` prints them.

use numpy::{PyArray2, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

use reebcat::scalar::contour_tree::{check_values_len, merge_trees};
use reebcat::scalar::grid::check_samples;
use reebcat::scalar::join_split::merge_trees_of_cancellable;
use reebcat::scalar::{branch_decomposition, subtree_measures, w_diameter, Grid, Measure, VertexOrder};

use crate::arrays::{ndarray, real_values};
use crate::{err, input, interruptible};

/// The contour tree of a scalar field on a regular grid (unaugmented: its
/// supernodes and superarcs), its branches and its persistence pairs.
#[pyclass(module = "reebcat", frozen)]
#[derive(Clone)]
pub struct ContourTree {
    /// Number of samples.
    #[pyo3(get)]
    vertices: usize,
    /// Vertex id of each supernode, by increasing (perturbed) value.
    #[pyo3(get)]
    nodes: Vec<u32>,
    /// The value at each supernode.
    #[pyo3(get)]
    values: Vec<f64>,
    /// 'min', 'max' or 'saddle' for each supernode.
    #[pyo3(get)]
    kinds: Vec<String>,
    /// Superarcs (lower node index, upper node index, regular vertices on it).
    #[pyo3(get)]
    arcs: Vec<(u32, u32, u32)>,
    /// The W-diameter of the tree.
    #[pyo3(get)]
    w_diameter: usize,
    /// The branch measure: 'height', 'volume' or 'subtree-height'.
    #[pyo3(get)]
    measure: String,
    /// Superarc indices of each branch, in increasing value (row i of `branches`).
    #[pyo3(get)]
    branch_arcs: Vec<Vec<u32>>,
    /// The essential pair (global minimum, global maximum), as TTK pairs it.
    #[pyo3(get)]
    essential_pair: (f64, f64),
    /// Read through the array getters.
    rows: Rows,
}

/// What the array getters build their arrays from.
#[derive(Clone)]
struct Rows {
    /// (extremum node, saddle node, parent or -1, importance or inf) per branch.
    branches: Vec<(u32, u32, i64, f64)>,
    sublevel: Vec<[f64; 2]>,
    superlevel: Vec<[f64; 2]>,
}

#[pymethods]
impl ContourTree {
    /// The branch decomposition, least important first (the master branch last),
    /// as a NumPy structured array with fields `extremum` and `saddle` (node
    /// indices; the master's saddle is its other extremum), `parent` (branch
    /// index, -1 for the master) and `importance` (inf for the master).
    #[getter]
    fn branches<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let np = py.import("numpy")?;
        let dtype = vec![("extremum", "i8"), ("saddle", "i8"), ("parent", "i8"), ("importance", "f8")];
        let rows: Vec<(i64, i64, i64, f64)> =
            self.rows.branches.iter().map(|&(e, s, p, i)| (i64::from(e), i64::from(s), p, i)).collect();
        let kwargs = PyDict::new(py);
        kwargs.set_item("dtype", dtype)?;
        np.call_method("array", (rows,), Some(&kwargs))
    }

    /// The 0-dimensional persistence pairs (birth, death) of the sublevel-set
    /// filtration as a (k, 2) float array (reebcat's split tree; TTK's join tree,
    /// gudhi's lower-star persistence), without the essential pair.
    #[getter]
    fn sublevel_pairs<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        pairs_array(py, &self.rows.sublevel)
    }

    /// The pairs (birth, death) of the superlevel-set filtration (reebcat's join
    /// tree; TTK's split tree), without the essential pair.
    #[getter]
    fn superlevel_pairs<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        pairs_array(py, &self.rows.superlevel)
    }

    /// A tree from its parts (what pickling calls, with the parts `__reduce__` gives).
    #[new]
    fn new(parts: Parts) -> ContourTree {
        let (vertices, nodes, values, kinds, arcs, w_diameter, measure, branch_arcs, essential_pair, branches, sublevel, superlevel) =
            parts;
        ContourTree {
            vertices,
            nodes,
            values,
            kinds,
            arcs,
            w_diameter,
            measure,
            branch_arcs,
            essential_pair,
            rows: Rows { branches, sublevel, superlevel },
        }
    }

    /// Pickling: the class and the tree's parts.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let t = slf.get();
        let parts: Parts = (
            t.vertices,
            t.nodes.clone(),
            t.values.clone(),
            t.kinds.clone(),
            t.arcs.clone(),
            t.w_diameter,
            t.measure.clone(),
            t.branch_arcs.clone(),
            t.essential_pair,
            t.rows.branches.clone(),
            t.rows.sublevel.clone(),
            t.rows.superlevel.clone(),
        );
        Ok((slf.get_type().into_any(), (parts,).into_pyobject(py)?))
    }

    fn __repr__(&self) -> String {
        format!(
            "ContourTree({} vertices, {} nodes, {} arcs, {} branches by {}, w_diameter={})",
            self.vertices,
            self.nodes.len(),
            self.arcs.len(),
            self.rows.branches.len(),
            self.measure,
            self.w_diameter
        )
    }
}

/// The parts `ContourTree.__reduce__` writes, in its order.
type Parts = (
    usize,
    Vec<u32>,
    Vec<f64>,
    Vec<String>,
    Vec<(u32, u32, u32)>,
    usize,
    String,
    Vec<Vec<u32>>,
    (f64, f64),
    Vec<(u32, u32, i64, f64)>,
    Vec<[f64; 2]>,
    Vec<[f64; 2]>,
);

/// A (k, 2) float array of pairs.
fn pairs_array<'py>(py: Python<'py>, pairs: &[[f64; 2]]) -> PyResult<Bound<'py, PyArray2<f64>>> {
    if pairs.is_empty() {
        return Ok(PyArray2::zeros(py, [0, 2], false));
    }
    let rows: Vec<Vec<f64>> = pairs.iter().map(|p| p.to_vec()).collect();
    PyArray2::from_vec2(py, &rows).map_err(|e| input(e.to_string()))
}

/// contour_tree(values, shape, *, measure="subtree-height") -> ContourTree
///
/// The contour tree of `values` sampled on a grid of `shape = (nx, ny, nz)`
/// samples, x fastest (a C-ordered array of shape (nz, ny, nx), or flat: any
/// other shape is refused), triangulated by the six Freudenthal tetrahedra of
/// each cube, with its branch decomposition by `measure` ('height', 'volume' or
/// 'subtree-height') and persistence pairs, as `reebcat contour-tree --grid
/// NXxNYxNZ --json --pairs --measure M`. Values must be real (see `classify`).
/// Ctrl-C stops it.
#[pyfunction]
#[pyo3(signature = (values, shape, *, measure="subtree-height"))]
pub fn contour_tree(
    py: Python<'_>,
    values: &Bound<'_, PyAny>,
    shape: (usize, usize, usize),
    measure: &str,
) -> PyResult<ContourTree> {
    let grid = Grid::new(shape.0, shape.1, shape.2).map_err(err)?;
    let measure = Measure::parse(measure)
        .map_err(|_| input(format!("measure '{measure}': expected 'height', 'volume' or 'subtree-height'")))?;
    let a = ndarray(values, "values")?;
    match a.shape() {
        [n] => check_values_len(*n, grid.n_vertices()).map_err(err)?,
        &[z, y, x] if [x, y, z] == [shape.0, shape.1, shape.2] => {}
        s => {
            return Err(input(format!(
                "values: an array of shape (nz, ny, nx) = ({}, {}, {}) for the grid (nx, ny, nz) = {shape:?}, or flat \
                 with {} values, was expected; got shape {s:?}",
                shape.2,
                shape.1,
                shape.0,
                grid.n_vertices()
            )))
        }
    }
    let values = real_values(&a, "values", &|i| {
        let [x, y, z] = grid.coords(i as u32);
        format!("sample {i} at (x, y, z) = ({x}, {y}, {z})")
    })?;
    check_samples(&values, grid, "values").map_err(err)?;
    interruptible(py, move |cancel| {
        let order = VertexOrder::new(&values)?;
        cancel.check()?;
        let (join, split) = merge_trees_of_cancellable(&grid, &order, cancel)?;
        let pairs = |t: &reebcat::scalar::MergeTree| -> Vec<[f64; 2]> {
            t.persistence_pairs(&order).iter().map(|&(b, d)| [values[b as usize], values[d as usize]]).collect()
        };
        let (sublevel, superlevel) = (pairs(&split), pairs(&join));
        let ends = (order.sorted.first(), order.sorted.last());
        let essential_pair = match ends {
            (Some(&lo), Some(&hi)) => (values[lo as usize], values[hi as usize]),
            _ => (f64::NAN, f64::NAN),
        };
        let ct = merge_trees(&join, &split, order, values.clone())?;
        cancel.check()?;
        let st = ct.supertree();
        let bd = branch_decomposition(&ct, &st, &subtree_measures(&st), measure)?;
        cancel.check()?;
        let node = |v: u32| st.node_of[v as usize];
        Ok(ContourTree {
            vertices: ct.n_vertices(),
            values: st.nodes.iter().map(|&v| ct.values[v as usize]).collect(),
            kinds: st.nodes.iter().map(|&v| ct.kind(v).as_str().to_string()).collect(),
            arcs: st.arcs.iter().map(|a| (a.lo, a.hi, a.n_regular)).collect(),
            w_diameter: w_diameter(&st),
            measure: measure.as_str().to_string(),
            branch_arcs: bd.branches.iter().map(|b| b.arcs.clone()).collect(),
            essential_pair,
            rows: Rows {
                branches: bd
                    .branches
                    .iter()
                    .map(|b| (node(b.extremum), node(b.saddle), b.parent.map_or(-1, |p| p as i64), b.importance))
                    .collect(),
                sublevel,
                superlevel,
            },
            nodes: st.nodes.clone(),
        })
    })
}
