//! Summary statistics of a complex: counts, boundary, orientability, Euler
//! characteristic and degree histograms (what `reebcat mesh info` prints).

use std::collections::BTreeMap;

use serde::Serialize;

use super::Complex;

/// Counts and histograms of a [`Complex`].
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct MeshStats {
    /// Number of vertices.
    pub vertices: usize,
    /// Number of edges.
    pub edges: usize,
    /// Number of triangles.
    pub triangles: usize,
    /// Number of tetrahedra.
    pub tetrahedra: usize,
    /// Whether every triangle lies in two tetrahedra.
    pub closed: bool,
    /// Number of triangles in only one tetrahedron.
    pub boundary_triangles: usize,
    /// Whether the complex is orientable.
    pub orientable: bool,
    /// `V - E + F - T` (0 for every closed 3-manifold).
    pub euler_characteristic: i64,
    /// Edge degree (tetrahedra at the edge) → number of edges.
    pub edge_degrees: BTreeMap<usize, usize>,
    /// Vertex degree (edges at the vertex) → number of vertices.
    pub vertex_degrees: BTreeMap<usize, usize>,
}

impl MeshStats {
    /// The statistics of `cx`. Complexity: O(V + E + T).
    pub fn of(cx: &Complex) -> MeshStats {
        let mut edge_degrees = BTreeMap::new();
        for e in 0..cx.n_edges() {
            *edge_degrees.entry(cx.edge_degree(e)).or_insert(0) += 1;
        }
        let mut vertex_degrees = BTreeMap::new();
        for v in 0..cx.n_vertices() as u32 {
            *vertex_degrees.entry(cx.vertex_degree(v)).or_insert(0) += 1;
        }
        MeshStats {
            vertices: cx.n_vertices(),
            edges: cx.n_edges(),
            triangles: cx.n_triangles(),
            tetrahedra: cx.n_tets(),
            closed: cx.is_closed(),
            boundary_triangles: cx.boundary_triangles().count(),
            orientable: cx.is_orientable(),
            euler_characteristic: cx.n_vertices() as i64 - cx.n_edges() as i64
                + cx.n_triangles() as i64
                - cx.n_tets() as i64,
            edge_degrees,
            vertex_degrees,
        }
    }
}
