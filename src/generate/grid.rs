//! Freudenthal (Kuhn) triangulation of a box of `nx × ny × nz` unit cubes: every
//! cube is cut into 6 tetrahedra along its main diagonal, consistently across
//! cubes (as in the thesis's Figure 9.2 cube). A 3-ball, so it has boundary.
//! Used for large inputs (60 × 60 × 46 gives 993,600 tetrahedra).

use super::RawMesh;
use crate::error::{Error, Result};

/// The triangulated box with vertex `(i, j, k)` at position `(i, j, k)`.
/// Complexity: O(nx·ny·nz).
pub fn freudenthal_box(nx: usize, ny: usize, nz: usize) -> Result<RawMesh> {
    if nx == 0 || ny == 0 || nz == 0 {
        return Err(Error::Input("grid dimensions must be positive".into()));
    }
    let (px, py, pz) = (nx + 1, ny + 1, nz + 1);
    let n = px
        .checked_mul(py)
        .and_then(|a| a.checked_mul(pz))
        .filter(|&n| n < u32::MAX as usize);
    let n = n.ok_or_else(|| Error::Input("grid too large for 32-bit vertex ids".into()))?;
    let id = |i: usize, j: usize, k: usize| ((k * py + j) * px + i) as u32;
    let mut positions = Vec::with_capacity(n);
    for k in 0..pz {
        for j in 0..py {
            for i in 0..px {
                positions.push([i as f64, j as f64, k as f64]);
            }
        }
    }
    const PERMS: [[usize; 3]; 6] = [
        [0, 1, 2],
        [0, 2, 1],
        [1, 0, 2],
        [1, 2, 0],
        [2, 0, 1],
        [2, 1, 0],
    ];
    let mut tets = Vec::with_capacity(6 * nx * ny * nz);
    for k in 0..nz {
        for j in 0..ny {
            for i in 0..nx {
                for p in PERMS {
                    // Walk from the low corner to the high corner, one axis at a time.
                    let mut c = [i, j, k];
                    let mut t = [id(c[0], c[1], c[2]); 4];
                    for (s, &axis) in p.iter().enumerate() {
                        c[axis] += 1;
                        t[s + 1] = id(c[0], c[1], c[2]);
                    }
                    tets.push(t);
                }
            }
        }
    }
    Ok(RawMesh {
        n_vertices: n,
        tets,
        positions: Some(positions),
    })
}
