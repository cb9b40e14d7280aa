//! Freudenthal (Kuhn) triangulation of a box of `nx × ny × nz` unit cubes: every
//! cube is cut into 6 tetrahedra along its main diagonal, consistently across
//! cubes (as in the thesis's Figure 9.2 cube). A 3-ball, so it has boundary.
//! Used for large inputs (60 × 60 × 46 gives 993,600 tetrahedra). The tetrahedra
//! are those of the scalar module's [`Grid`] (one implementation of the split).

use super::RawMesh;
use crate::error::{Error, Result};
use crate::scalar::grid::Grid;

/// The triangulated box with vertex `(i, j, k)` at position `(i, j, k)`.
/// Complexity: O(nx·ny·nz).
pub fn freudenthal_box(nx: usize, ny: usize, nz: usize) -> Result<RawMesh> {
    if nx == 0 || ny == 0 || nz == 0 {
        return Err(Error::Input("grid dimensions must be positive".into()));
    }
    let grid = Grid::new(nx + 1, ny + 1, nz + 1)
        .map_err(|_| Error::Input("grid too large for 32-bit vertex ids".into()))?;
    let n = (nx + 1) * (ny + 1) * (nz + 1);
    let positions = (0..n as u32)
        .map(|v| {
            let [i, j, k] = grid.coords(v);
            [i as f64, j as f64, k as f64]
        })
        .collect();
    Ok(RawMesh { n_vertices: n, tets: grid.tets(), positions: Some(positions) })
}
