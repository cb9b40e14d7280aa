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

/// A solid torus `D² × S¹`: the Freudenthal box of `nx × ny × nz` cubes with its
/// faces `k = 0` and `k = nz` identified (`nz ≥ 3`, so that no tetrahedron meets
/// itself or another twice across the seam). The subdivision is translation
/// invariant, so the identified tetrahedra fit. Positions are those of the layer
/// `0 ≤ k < nz`. Complexity: O(nx·ny·nz).
pub fn freudenthal_solid_torus(nx: usize, ny: usize, nz: usize) -> Result<RawMesh> {
    if nz < 3 {
        return Err(Error::Input(format!("a solid torus needs at least 3 layers to close up, not {nz}")));
    }
    let open = freudenthal_box(nx, ny, nz)?;
    let grid = Grid::new(nx + 1, ny + 1, nz + 1).map_err(|_| Error::Input("grid too large for 32-bit vertex ids".into()))?;
    let layer = (nx + 1) * (ny + 1);
    // Vertex (i, j, k) of the box becomes (i, j, k mod nz).
    let wrap = |v: u32| -> u32 {
        let [i, j, k] = grid.coords(v);
        let k = k as usize % nz;
        (k * layer + j as usize * (nx + 1) + i as usize) as u32
    };
    let tets = open.tets.iter().map(|t| t.map(wrap)).collect();
    let positions = open.positions.map(|p| {
        let mut out = vec![[0.0; 3]; layer * nz];
        for (v, &x) in p.iter().enumerate() {
            let w = wrap(v as u32) as usize;
            if (x[2] as usize) < nz {
                out[w] = x;
            }
        }
        out
    });
    Ok(RawMesh { n_vertices: layer * nz, tets, positions })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::Complex;

    #[test]
    fn the_solid_torus_has_the_euler_characteristic_and_boundary_of_one() {
        for (nx, ny, nz) in [(1, 1, 3), (2, 3, 4), (3, 2, 5)] {
            let raw = freudenthal_solid_torus(nx, ny, nz).unwrap();
            let cx = Complex::build(raw.n_vertices, raw.tets.clone(), "torus").unwrap();
            // χ(D² × S¹) = 0 and the boundary is a torus: χ(∂) = 0, counted by hand
            // from the boundary triangles' vertices, edges and faces.
            let (v, e, f, t) = (cx.n_vertices() as i64, cx.n_edges() as i64, cx.n_triangles() as i64, cx.n_tets() as i64);
            assert_eq!(v - e + f - t, 0, "{nx}x{ny}x{nz}");
            let bt: Vec<usize> = cx.boundary_triangles().collect();
            let bv = (0..cx.n_vertices() as u32).filter(|&x| cx.is_boundary_vertex(x)).count() as i64;
            let be = (0..cx.n_edges()).filter(|&x| cx.is_boundary_edge(x)).count() as i64;
            assert_eq!(bv - be + bt.len() as i64, 0);
            // Boundary vertices: those of the grid's side walls, one ring per layer.
            assert_eq!(bv as usize, 2 * (nx + ny) * nz);
            assert!(cx.is_orientable());
        }
        assert!(freudenthal_solid_torus(2, 2, 2).is_err());
    }
}
