//! The boundary of the 4-simplex: the smallest triangulated 3-sphere (5 vertices,
//! 5 tetrahedra, every edge of degree 3, every vertex of degree 4).

use super::RawMesh;

/// The five facets of the 4-simplex on vertices `0..5`.
pub fn boundary_4simplex() -> RawMesh {
    let tets = (0..5u32)
        .map(|skip| {
            let v: Vec<u32> = (0..5).filter(|&x| x != skip).collect();
            [v[0], v[1], v[2], v[3]]
        })
        .collect();
    RawMesh {
        n_vertices: 5,
        tets,
        positions: None,
    }
}
