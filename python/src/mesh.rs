//! `read_mesh` and `freudenthal_box`: meshes as NumPy arrays.

use std::path::PathBuf;

use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::{err, input, interruptible};

/// A mesh read from a file: name, points (or None), tetrahedra, point-data fields.
/// `classify(mesh, "f", "g")` and `reeb_space(mesh, "f", "g")` take it as it is.
#[pyclass(module = "reebcat", frozen)]
pub struct MeshData {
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
        if p.is_empty() {
            return Ok(Some(PyArray2::zeros(py, [0, 3], false)));
        }
        let rows: Vec<Vec<f64>> = p.iter().map(|x| x.to_vec()).collect();
        Ok(Some(PyArray2::from_vec2(py, &rows).map_err(|e| input(e.to_string()))?))
    }

    /// Number of vertices.
    #[getter]
    fn n_vertices(&self) -> usize {
        self.data.complex.n_vertices()
    }

    /// The tetrahedra as an (m, 4) int64 array of vertex ids.
    #[getter]
    fn tetrahedra<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<i64>>> {
        let rows: Vec<Vec<i64>> =
            self.data.complex.tets().iter().map(|t| t.iter().map(|&v| i64::from(v)).collect()).collect();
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

    /// One point-data field, as `fields[name]`; an unknown name is a
    /// `ReebcatError` naming the fields there are (as the CLI's `--fields`).
    fn field<'py>(&self, py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyArray1<f64>>> {
        Ok(PyArray1::from_slice(py, self.data.field(name).map_err(err)?))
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
pub fn read_mesh(py: Python<'_>, path: PathBuf) -> PyResult<MeshData> {
    // Ctrl-C returns at once; the read finishes on its worker thread and is dropped.
    let data = interruptible(py, move |_| reebcat::io::read_mesh(&path))?;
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
pub fn freudenthal_box<'py>(
    py: Python<'py>,
    nx: usize,
    ny: usize,
    nz: usize,
) -> PyResult<(Bound<'py, PyArray2<f64>>, Bound<'py, PyArray2<i64>>)> {
    let raw = reebcat::generate::freudenthal_box(nx, ny, nz).map_err(err)?;
    let positions = raw.positions.unwrap_or_default();
    let points: Vec<Vec<f64>> = positions.iter().map(|p| p.to_vec()).collect();
    let tets: Vec<Vec<i64>> = raw.tets.iter().map(|t| t.iter().map(|&v| i64::from(v)).collect()).collect();
    Ok((
        PyArray2::from_vec2(py, &points).map_err(|e| input(e.to_string()))?,
        PyArray2::from_vec2(py, &tets).map_err(|e| input(e.to_string()))?,
    ))
}
