//! Mesh generators: closed 3-manifolds with controlled topology and widely varying
//! degrees, boxes for benchmarks, and random PL maps — all reproducible from a seed.
//!
//! | generator | manifold | module |
//! |---|---|---|
//! | boundary of the 4-simplex | `S^3` | [`simplex`] |
//! | random bistellar moves | preserves the input's (`S^3` from the 4-simplex) | [`bistellar`] |
//! | sphere bundles over `S^1` | `S^2 × S^1`, `S^2 ×~ S^1` | [`bundle`] |
//! | Freudenthal box | 3-ball (with boundary) | [`grid`] |
//! | periodic Freudenthal box | solid torus `D² × S¹` (with boundary) | [`grid`] |
//! | a vertex star cut from a bistellar sphere | 3-ball (with boundary) | [`bistellar`] |
//! | random maps | integer (ties) or float values | [`maps`] |

pub mod bistellar;
pub mod bundle;
pub mod grid;
pub mod maps;
pub mod rng;
pub mod simplex;

pub use bistellar::{cut_vertex_star, random_sphere, random_walk, Walk};
pub use bundle::sphere_bundle;
pub use grid::{freudenthal_box, freudenthal_solid_torus};
pub use maps::{atoms_map, random_integer_map, random_map, MapKind};
pub use rng::{Rng, SplitMix64};
pub use simplex::boundary_4simplex;

use crate::error::Result;
use crate::io::MeshData;
use crate::mesh::Complex;

/// Tetrahedra on vertices `0..n_vertices`, before validation.
#[derive(Clone, Debug, PartialEq)]
pub struct RawMesh {
    /// Number of vertices.
    pub n_vertices: usize,
    /// The tetrahedra.
    pub tets: Vec<[u32; 4]>,
    /// Domain positions, when the generator has them.
    pub positions: Option<Vec<[f64; 3]>>,
}

impl RawMesh {
    /// Validates the complex and wraps it as [`MeshData`] named `name`, without fields.
    pub fn into_mesh_data(self, name: &str) -> Result<MeshData> {
        let complex = Complex::build(self.n_vertices, self.tets, name)?;
        Ok(MeshData {
            complex,
            positions: self.positions,
            fields: Vec::new(),
            name: name.to_string(),
        })
    }
}
