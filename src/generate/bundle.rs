//! Sphere bundles over the circle: `S^2 × S^1` (orientable) and the twisted
//! `S^2 ×~ S^1` (non-orientable), as simplicial complexes.
//!
//! Take the octahedron (6 vertices `±e_x, ±e_y, ±e_z`, 8 triangles) and `L >= 3`
//! copies of it. Layer `i` is `S^2 × [i, i+1]`: over each triangle `a < b < c`
//! the prism is cut into the three tetrahedra of the staircase
//! `[a b c a'], [b c a' b'], [c a' b' c']` (primes on the upper copy). Cutting by
//! the vertex order makes every square side of a prism carry the same diagonal
//! from both sides, so the layers are simplicial. The top of the last layer is
//! glued to the bottom of the first by the identity (`S^2 × S^1`) or by the
//! reflection `x -> -x` (a simplicial, orientation-reversing automorphism of the
//! octahedron; the mapping torus is `S^2 ×~ S^1`). With at least 3 layers no two
//! simplices have the same vertex set: copies `i` and `j` share simplices only
//! when `|i - j| <= 1` (mod L), through one layer.

use super::RawMesh;
use crate::error::{Error, Result};

/// Octahedron labels: 0 = +x, 1 = −x, 2 = +y, 3 = −y, 4 = +z, 5 = −z.
fn octahedron() -> Vec<[u32; 3]> {
    let mut t = Vec::new();
    for x in [0, 1] {
        for y in [2, 3] {
            for z in [4, 5] {
                t.push([x, y, z]);
            }
        }
    }
    t
}

/// The reflection `x -> -x`.
fn reflect(v: u32) -> u32 {
    match v {
        0 => 1,
        1 => 0,
        v => v,
    }
}

/// The most layers [`sphere_bundle`] builds: 2^20 layers are 6.3 million vertices
/// and 25 million tetrahedra (a few GB once validated). Above that the request is
/// a mistake (2^64 − 1 overflowed the allocation, 10^8 asked for 38 GB).
pub const MAX_LAYERS: usize = 1 << 20;

/// `S^2 × S^1` (`twisted = false`) or `S^2 ×~ S^1` (`twisted = true`) with
/// `layers` layers: `6 L` vertices, `24 L` tetrahedra. Complexity: O(L).
pub fn sphere_bundle(layers: usize, twisted: bool) -> Result<RawMesh> {
    if layers < 3 {
        return Err(Error::Input(format!(
            "a sphere bundle needs at least 3 layers to be simplicial, not {layers}"
        )));
    }
    if layers > MAX_LAYERS {
        return Err(Error::Input(format!(
            "{layers} layers is too many: at most {MAX_LAYERS} (6 vertices and 24 tetrahedra per layer)"
        )));
    }
    let id = |copy: usize, v: u32| (copy * 6) as u32 + v;
    let mut tets = Vec::with_capacity(24 * layers);
    for i in 0..layers {
        let last = i + 1 == layers;
        let up = |v: u32| {
            if !last {
                id(i + 1, v)
            } else if twisted {
                id(0, reflect(v))
            } else {
                id(0, v)
            }
        };
        for [a, b, c] in octahedron() {
            let (a0, b0, c0) = (id(i, a), id(i, b), id(i, c));
            let (a1, b1, c1) = (up(a), up(b), up(c));
            tets.push([a0, b0, c0, a1]);
            tets.push([b0, c0, a1, b1]);
            tets.push([c0, a1, b1, c1]);
        }
    }
    Ok(RawMesh {
        n_vertices: 6 * layers,
        tets,
        positions: None,
    })
}
