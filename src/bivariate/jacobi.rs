//! The Jacobi set: every edge's type read from its link (THEORY §2, thesis §7.2).
//!
//! For edge `ab` with link cycle `v_1 … v_d`, each `v_i` lies on one side of the
//! line through `F(a), F(b)` (exact SoS `orient2d`, never zero). `T_i = a b v_i v_{i+1}`
//! is an exit tetrahedron when `v_i, v_{i+1}` lie on different sides; there are
//! `2k` of them (Lemma 7.2: sign changes around a cycle are even), and `k` is the
//! type: 0 definite, 1 regular, `k ≥ 2` indefinite. Boundary edges (path links)
//! have no type.
//!
//! Complexity: O(d log d) per edge (the link walk), O(Σ d) = O(T) for the mesh.

use super::fiber::BivariateMesh;
use crate::mesh::EdgeLink;
use crate::predicates::Sign;

/// The type of one edge, with the data it was read from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EdgeType {
    /// The edge id.
    pub edge: u32,
    /// The link cycle and its tetrahedra.
    pub link: EdgeLink,
    /// Side of each link vertex: positive = left of `F(a) → F(b)` ("above"), `[a, b]` sorted.
    pub sides: Vec<Sign>,
    /// Indices `i` (into `link.tets`) of the exit tetrahedra `a b v_i v_{i+1}`, in cycle order.
    pub exits: Vec<usize>,
    /// `k`: half the number of exit tetrahedra; `None` for a boundary edge.
    pub k: Option<u32>,
}

impl EdgeType {
    /// Whether the edge is in the Jacobi set (interior and not regular).
    pub fn is_jacobi(&self) -> bool {
        matches!(self.k, Some(k) if k != 1)
    }
}

/// Classifies edge `e` from the sides of its link vertices.
pub fn edge_type(mesh: &BivariateMesh, e: u32) -> EdgeType {
    let cx = mesh.complex();
    let link = cx.edge_link(e as usize);
    let [a, b] = link.edge;
    let sides: Vec<Sign> = link
        .vertices
        .iter()
        .map(|&v| mesh.exact().orient(a, b, v))
        .collect();
    let d = link.vertices.len();
    let n_tets = link.tets.len();
    let exits: Vec<usize> = (0..n_tets)
        .filter(|&i| sides[i] != sides[(i + 1) % d])
        .collect();
    let k = if link.closed {
        Some(exits.len() as u32 / 2)
    } else {
        None
    };
    EdgeType {
        edge: e,
        link,
        sides,
        exits,
        k,
    }
}

/// The types of all edges, and the Jacobi set.
#[derive(Clone, Debug)]
pub struct JacobiSet {
    /// Per edge id.
    pub edges: Vec<EdgeType>,
}

impl JacobiSet {
    /// Classifies every edge, in parallel (rayon). O(T).
    pub fn new(mesh: &BivariateMesh) -> JacobiSet {
        use rayon::prelude::*;
        JacobiSet {
            edges: (0..mesh.complex().n_edges() as u32)
                .into_par_iter()
                .map(|e| edge_type(mesh, e))
                .collect(),
        }
    }
    /// Type of edge `e` (`None` on the boundary).
    pub fn k(&self, e: u32) -> Option<u32> {
        self.edges[e as usize].k
    }
    /// Ids of the Jacobi edges (type 0 or ≥ 2), increasing.
    pub fn jacobi_edges(&self) -> Vec<u32> {
        self.edges
            .iter()
            .filter(|t| t.is_jacobi())
            .map(|t| t.edge)
            .collect()
    }
    /// `(type, count)` for every type present among interior edges, increasing.
    pub fn counts(&self) -> Vec<(u32, usize)> {
        let mut m = std::collections::BTreeMap::new();
        for t in &self.edges {
            if let Some(k) = t.k {
                *m.entry(k).or_insert(0usize) += 1;
            }
        }
        m.into_iter().collect()
    }
    /// Number of boundary edges (not classified).
    pub fn n_boundary(&self) -> usize {
        self.edges.iter().filter(|t| t.k.is_none()).count()
    }
}

/// Vertex Jacobi type (THEORY §4.3): the cyclic list of Jacobi types of the central
/// edges in clockwise angular order, canonical up to rotation and reversal (the
/// lexicographically smallest), e.g. `[0, 2]`.
pub fn canonical_cyclic(types: &[u32]) -> Vec<u32> {
    let n = types.len();
    if n == 0 {
        return Vec::new();
    }
    let mut best: Option<Vec<u32>> = None;
    for rev in [false, true] {
        let seq: Vec<u32> = if rev {
            types.iter().rev().copied().collect()
        } else {
            types.to_vec()
        };
        for r in 0..n {
            let cand: Vec<u32> = (0..n).map(|i| seq[(i + r) % n]).collect();
            if best.as_ref().is_none_or(|b| cand < *b) {
                best = Some(cand);
            }
        }
    }
    best.unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::map::BivariateMap;
    use crate::mesh::Complex;

    #[test]
    fn types_on_the_four_simplex() {
        let tets = crate::generate::boundary_4simplex().tets;
        let cx = Complex::new(5, tets).unwrap();
        // Vertex 4 inside the triangle 0 1 2, vertex 3 far outside.
        let map = BivariateMap::new(vec![
            [0.0, 0.0],
            [4.0, 0.0],
            [0.0, 4.0],
            [10.0, 10.0],
            [1.0, 1.0],
        ])
        .unwrap();
        let mesh = BivariateMesh::new(&cx, &map).unwrap();
        let js = JacobiSet::new(&mesh);
        for t in &js.edges {
            assert_eq!(t.exits.len() % 2, 0);
            // Brute force: count link vertices on each side; d = 3, so k ≤ 1, and
            // k = 0 exactly when all three are on one side.
            let pos = t.sides.iter().filter(|&&s| s == Sign::Positive).count();
            assert_eq!(t.k == Some(0), pos == 0 || pos == 3);
        }
        // Edge 3-4: link {0,1,2}; the line through (10,10) and (1,1) is y = x:
        // 1 is below, 2 above, 0 on it (SoS decides): regular.
        let e = cx.edge_id(3, 4).unwrap() as u32;
        assert_eq!(js.k(e), Some(1));
        // Edge 0-1: all of 2, 3, 4 above the x axis: definite.
        assert_eq!(js.k(cx.edge_id(0, 1).unwrap() as u32), Some(0));
    }

    #[test]
    fn cyclic_canonical_form() {
        assert_eq!(canonical_cyclic(&[2, 0]), vec![0, 2]);
        assert_eq!(canonical_cyclic(&[2, 0, 0, 0]), vec![0, 0, 0, 2]);
        assert_eq!(canonical_cyclic(&[3, 0, 2]), vec![0, 2, 3]);
        assert_eq!(canonical_cyclic(&[0, 3, 2]), vec![0, 2, 3]);
    }
}
