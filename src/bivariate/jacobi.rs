//! The Jacobi set: every edge's type read from its link (THEORY §2, thesis §7.2).
//!
//! For edge `ab` with link cycle `v_1 … v_d`, each `v_i` lies on one side of the
//! line through `F(a), F(b)` (exact SoS `orient2d`, never zero). `T_i = a b v_i v_{i+1}`
//! is an exit tetrahedron when `v_i, v_{i+1}` lie on different sides; there are
//! `2k` of them (Lemma 7.2: sign changes around a cycle are even), and `k` is the
//! type: 0 definite, 1 regular, `k ≥ 2` indefinite.
//!
//! An edge in `∂M` has a path `v_0 … v_d` as link (`v_0`, `v_d` on `∂M`, the
//! triangles `a b v_0`, `a b v_d` in `∂M`) and no `k`; its *boundary type* `j` is the
//! number of sign changes along the path (proofs/boundary.md, "Boundary edges";
//! THEORY §9.1). `j = 1` is regular (the fiber's end slides along `∂M`); every other
//! `j` makes a *boundary Jacobi edge* with the label
//! [`crate::jacobi::boundary_label`]`(j)`: `j = 0` and even `j` (`v_0`, `v_d` on one
//! side) are folds of `F|∂M`.
//!
//! Complexity: O(d log d) per edge (the link walk), O(Σ d) = O(T) for the mesh.

use super::fiber::BivariateMesh;
use crate::error::{Error, Result};
use crate::mesh::EdgeLink;
use crate::predicates::Sign;

/// An edge's type as a central edge of a star carries it: interior with `k`, or in
/// `∂M` with `j` (proofs/boundary.md, "Boundary edges").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum EdgeKind {
    /// An interior edge of type `k` (link cycle with `2k` sign changes).
    Interior(u32),
    /// An edge in `∂M` with `j` sign changes along its link path.
    Boundary(u32),
}

impl EdgeKind {
    /// Whether the edge is not Jacobi: `k = 1`, resp. `j = 1`.
    pub fn is_regular(self) -> bool {
        matches!(self, EdgeKind::Interior(1) | EdgeKind::Boundary(1))
    }
    /// The Jacobi label (`k`, resp. [`crate::jacobi::boundary_label`]`(j)`); `None`
    /// when the number does not fit a label (`≥ 128`).
    pub fn label(self) -> Option<u8> {
        let fits = |x: u32| u8::try_from(x).ok().filter(|&x| x < crate::jacobi::BOUNDARY_LABEL);
        match self {
            EdgeKind::Interior(k) => fits(k),
            EdgeKind::Boundary(j) => fits(j).map(crate::jacobi::boundary_label),
        }
    }
}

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
    /// `j`: the number of exit tetrahedra (sign changes along the link path) of an
    /// edge in `∂M`; `None` for an interior edge (proofs/boundary.md, "Boundary edges").
    pub boundary_j: Option<u32>,
}

impl EdgeType {
    /// Whether the edge is in the (interior) Jacobi set: interior and not regular.
    pub fn is_jacobi(&self) -> bool {
        matches!(self.k, Some(k) if k != 1)
    }
    /// Whether the edge is a boundary Jacobi edge: in `∂M` with `j ≠ 1`.
    pub fn is_boundary_jacobi(&self) -> bool {
        matches!(self.boundary_j, Some(j) if j != 1)
    }
    /// Whether the edge lies in `∂M` (its link is a path).
    pub fn on_boundary(&self) -> bool {
        self.boundary_j.is_some()
    }
    /// Interior with `k` or in `∂M` with `j`.
    pub fn kind(&self) -> EdgeKind {
        match (self.k, self.boundary_j) {
            (Some(k), _) => EdgeKind::Interior(k),
            (None, j) => EdgeKind::Boundary(j.unwrap_or(self.exits.len() as u32)),
        }
    }
    /// The Jacobi label of the edge as the signature graph carries it: `k` for an
    /// interior edge, [`crate::jacobi::boundary_label`]`(j)` for an edge in `∂M`.
    /// An input error when the number does not fit a label (`≥ 128` sign changes:
    /// the two kinds of labels would collide), never a panic.
    pub fn label(&self) -> Result<u8> {
        let [a, b] = self.link.edge;
        self.kind().label().ok_or_else(|| {
            Error::Input(format!("edge {a}-{b}: {:?} does not fit a Jacobi label (at most 127)", self.kind()))
        })
    }
    /// For an edge in `∂M`, the side of the first path vertex `v_0`
    /// (`Positive` = above = left of `F(a) → F(b)`); `None` for an interior edge.
    pub fn v0_side(&self) -> Option<Sign> {
        if self.on_boundary() {
            self.sides.first().copied()
        } else {
            None
        }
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
    // A cycle has an even number of sign changes (Lemma 7.2); a path any number.
    let (k, boundary_j) = if link.closed {
        (Some(exits.len() as u32 / 2), None)
    } else {
        (None, Some(exits.len() as u32))
    };
    EdgeType {
        edge: e,
        link,
        sides,
        exits,
        k,
        boundary_j,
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
    /// Ids of the interior Jacobi edges (type 0 or ≥ 2), increasing.
    pub fn jacobi_edges(&self) -> Vec<u32> {
        self.edges
            .iter()
            .filter(|t| t.is_jacobi())
            .map(|t| t.edge)
            .collect()
    }
    /// Ids of the boundary Jacobi edges (in `∂M`, `j ≠ 1`), increasing.
    pub fn boundary_jacobi_edges(&self) -> Vec<u32> {
        self.edges
            .iter()
            .filter(|t| t.is_boundary_jacobi())
            .map(|t| t.edge)
            .collect()
    }
    /// Ids of all Jacobi edges, interior and boundary, increasing.
    pub fn all_jacobi_edges(&self) -> Vec<u32> {
        self.edges
            .iter()
            .filter(|t| t.is_jacobi() || t.is_boundary_jacobi())
            .map(|t| t.edge)
            .collect()
    }
    /// `(j, count)` for every boundary type present among edges in `∂M`, increasing.
    pub fn boundary_counts(&self) -> Vec<(u32, usize)> {
        let mut m = std::collections::BTreeMap::new();
        for t in &self.edges {
            if let Some(j) = t.boundary_j {
                *m.entry(j).or_insert(0usize) += 1;
            }
        }
        m.into_iter().collect()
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
    /// Number of edges in `∂M` (no interior type `k`; see [`Self::boundary_counts`]).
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
    fn boundary_types_on_one_tetrahedron_by_hand() {
        // Every edge of a single tetrahedron lies in ∂M with a link path of two
        // vertices: j = 1 when they are on opposite sides of the edge's line, else 0.
        let cx = Complex::new(4, vec![[0, 1, 2, 3]]).unwrap();
        // 3 inside triangle 0 1 2: edge 0-1 has 2 and 3 above (j = 0, a fold of F|∂M);
        // edge 0-3 points to (1, 1) from the origin, 1 = (4, 0) is below, 2 = (0, 4) above.
        let map = BivariateMap::new(vec![[0.0, 0.0], [4.0, 0.0], [0.0, 4.0], [1.0, 1.0]]).unwrap();
        let mesh = BivariateMesh::new(&cx, &map).unwrap();
        let js = JacobiSet::new(&mesh);
        assert_eq!(js.n_boundary(), 6);
        for t in &js.edges {
            assert_eq!(t.k, None);
            assert!(!t.is_jacobi());
            assert_eq!(t.link.vertices.len(), 2);
            assert_eq!(t.exits.len() as u32, t.boundary_j.unwrap());
        }
        let ty = |a: u32, b: u32| &js.edges[cx.edge_id(a, b).unwrap()];
        assert_eq!(ty(0, 1).boundary_j, Some(0));
        assert_eq!(ty(0, 1).v0_side(), Some(Sign::Positive));
        assert_eq!(ty(0, 1).label().unwrap(), crate::jacobi::boundary_label(0));
        assert_eq!(ty(0, 3).boundary_j, Some(1));
        assert!(!ty(0, 3).is_boundary_jacobi());
        // The outer edges of the triangle 0 1 2 are folds; the three to 3 are regular.
        assert_eq!(js.boundary_counts(), vec![(0, 3), (1, 3)]);
        let folds: Vec<u32> = [(0, 1), (0, 2), (1, 2)].iter().map(|&(a, b)| cx.edge_id(a, b).unwrap() as u32).collect();
        let mut got = js.boundary_jacobi_edges();
        got.sort_unstable();
        let mut want = folds.clone();
        want.sort_unstable();
        assert_eq!(got, want);
        assert_eq!(js.all_jacobi_edges(), got);
    }

    #[test]
    fn cyclic_canonical_form() {
        assert_eq!(canonical_cyclic(&[2, 0]), vec![0, 2]);
        assert_eq!(canonical_cyclic(&[2, 0, 0, 0]), vec![0, 0, 0, 2]);
        assert_eq!(canonical_cyclic(&[3, 0, 2]), vec![0, 2, 3]);
        assert_eq!(canonical_cyclic(&[0, 3, 2]), vec![0, 2, 3]);
    }
}
