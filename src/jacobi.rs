//! Jacobi types of the edges at a central vertex, and the vertex Jacobi type
//! (thesis Lemma 7.4, THEORY §4.3).
//!
//! For the central edge `C v_i`, its link in the star `C * L` is the cycle of
//! neighbours of `v_i` in `L`. The line through `c` and `F(v_i)` splits them: `v_j`
//! is on the clockwise side when `r_j` lies in the half-turn starting at `r_i`
//! ([`Dtp::clockwise_of`]). Counting the link edges whose ends are on different
//! sides gives `2k`: `k = 0` definite, `k = 1` regular, `k >= 2` indefinite of type `k`.
//!
//! The vertex Jacobi type lists the types of the non-regular edges in clockwise ray
//! order, up to rotation and reversal; it prints as `(0,2)`, `(2,2,2,2)` or `()`.

use std::fmt;

use crate::dtp::Dtp;
use crate::sphere::Sphere;

/// The Jacobi type of an edge of the star (thesis §7.2, Lemmas 7.1–7.3).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum EdgeType {
    /// No sign change: the fiber on one side is a circle around the edge.
    Definite,
    /// Two sign changes: not a Jacobi edge.
    Regular,
    /// `2k` sign changes, `k >= 2`.
    Indefinite(u8),
}

impl EdgeType {
    /// From half the number of sign changes `k`.
    pub fn from_half_changes(k: usize) -> EdgeType {
        match k {
            0 => EdgeType::Definite,
            1 => EdgeType::Regular,
            k => EdgeType::Indefinite(u8::try_from(k).unwrap_or(u8::MAX)),
        }
    }
    /// The number `k` (0 definite, 1 regular, `k` indefinite of type `k`).
    pub fn k(self) -> u8 {
        match self {
            EdgeType::Definite => 0,
            EdgeType::Regular => 1,
            EdgeType::Indefinite(k) => k,
        }
    }
    /// Whether this is a Jacobi edge (definite or indefinite).
    pub fn is_jacobi(self) -> bool {
        self != EdgeType::Regular
    }
}

impl fmt::Display for EdgeType {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            EdgeType::Definite => write!(f, "definite"),
            EdgeType::Regular => write!(f, "regular"),
            EdgeType::Indefinite(k) => write!(f, "indefinite type {k}"),
        }
    }
}

/// Flag bit of a Jacobi label that belongs to an edge *in* `∂M` (proofs/boundary.md,
/// "Boundary edges"): the label of a boundary Jacobi edge with `j` sign changes along
/// its link path is `BOUNDARY_LABEL | j`, so that it never equals an interior edge's
/// type `k` (at most [`crate::predict::MAX_TYPE`] `< 0x80`). Text form `b{j}`.
pub const BOUNDARY_LABEL: u8 = 0x80;

/// The Jacobi label of a boundary edge with `j` sign changes along its link path.
pub fn boundary_label(j: u8) -> u8 {
    debug_assert!(j < BOUNDARY_LABEL, "boundary edge type {j} does not fit a label");
    BOUNDARY_LABEL | j
}

/// `Some(j)` for the label of a boundary edge, `None` for an interior edge's type.
pub fn boundary_type_of_label(label: u8) -> Option<u8> {
    (label & BOUNDARY_LABEL != 0).then_some(label & !BOUNDARY_LABEL)
}

/// A Jacobi label as text: `k` for an interior edge, `b{j}` for a boundary edge.
pub fn label_text(label: u8) -> String {
    match boundary_type_of_label(label) {
        Some(j) => format!("b{j}"),
        None => label.to_string(),
    }
}

/// Parses [`label_text`].
pub fn parse_label(text: &str) -> Option<u8> {
    match text.strip_prefix('b') {
        Some(j) => j.parse::<u8>().ok().filter(|&j| j < BOUNDARY_LABEL).map(boundary_label),
        None => text.parse::<u8>().ok().filter(|&k| k < BOUNDARY_LABEL),
    }
}

/// Whether a Jacobi label is that of a regular edge: an interior edge of type 1,
/// or a boundary edge whose link path changes side once (proofs/boundary.md,
/// Lemma B7).
pub fn is_regular_label(label: u8) -> bool {
    label == 1 || label == boundary_label(1)
}

/// The Jacobi label of every central edge `C v` of a boundary vertex with link
/// `disk` (proofs/boundary.md, Lemmas B7, B9): for `v` inside the disk its link is
/// the cycle of `v`'s neighbours and the label is its type `k` (half the sign
/// changes, as [`edge_types`]); for `v` on the disk's boundary `C v` lies in `∂M`,
/// its link is the path of `v`'s neighbours, and the label is
/// [`boundary_label`]`(j)` for the `j` sign changes along the path.
///
/// Complexity: `O(n)` overall.
pub fn disk_edge_labels(disk: &crate::disk::Disk, d: &Dtp) -> Vec<u8> {
    assert_eq!(disk.n(), d.n(), "disk and DTP must have the same vertices");
    (0..disk.n() as u32)
        .map(|i| {
            let nb = disk.neighbours(i);
            let m = nb.len();
            let steps = if disk.is_boundary(i) { m.saturating_sub(1) } else { m };
            let changes = (0..steps).filter(|&k| d.clockwise_of(i, nb[k]) != d.clockwise_of(i, nb[(k + 1) % m])).count();
            if disk.is_boundary(i) {
                boundary_label(u8::try_from(changes).unwrap_or(BOUNDARY_LABEL - 1).min(BOUNDARY_LABEL - 1))
            } else {
                EdgeType::from_half_changes(changes / 2).k()
            }
        })
        .collect()
}

/// Number of sign changes around the link cycle of `C v_i` (always even).
///
/// Complexity: `O(deg v_i)`.
pub fn sign_changes(s: &Sphere, d: &Dtp, i: u32) -> usize {
    let cyc = s.neighbours(i);
    let m = cyc.len();
    (0..m)
        .filter(|&k| d.clockwise_of(i, cyc[k]) != d.clockwise_of(i, cyc[(k + 1) % m]))
        .count()
}

/// The Jacobi type of every central edge `C v_i`, indexed by `i`.
///
/// Complexity: `O(n)` overall (the degrees sum to `6n - 12`).
pub fn edge_types(s: &Sphere, d: &Dtp) -> Vec<EdgeType> {
    assert_eq!(s.n(), d.n(), "sphere and DTP must have the same vertices");
    (0..s.n() as u32)
        .map(|i| EdgeType::from_half_changes(sign_changes(s, d, i) / 2))
        .collect()
}

/// A vertex Jacobi type: the `k`s of the Jacobi edges in clockwise ray order,
/// canonical under rotation and reversal (the lexicographically smallest of them).
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct VertexType(pub Vec<u8>);

impl VertexType {
    /// Canonical form of a cyclic list: smallest of its `2m` rotations and reflections.
    ///
    /// Complexity: `O(m^2)`.
    pub fn canonical(cyc: &[u8]) -> VertexType {
        let m = cyc.len();
        let mut best: Vec<u8> = cyc.to_vec();
        let rev: Vec<u8> = cyc.iter().rev().copied().collect();
        for r in 0..m {
            for src in [cyc, rev.as_slice()] {
                let cand: Vec<u8> = (0..m).map(|k| src[(r + k) % m]).collect();
                if cand < best {
                    best = cand;
                }
            }
        }
        VertexType(best)
    }
}

impl fmt::Display for VertexType {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "(")?;
        for (i, k) in self.0.iter().enumerate() {
            if i > 0 {
                write!(f, ",")?;
            }
            write!(f, "{}", label_text(*k))?;
        }
        write!(f, ")")
    }
}

/// The vertex Jacobi type of `C` for link `s` and DTP `d`.
///
/// Complexity: `O(n log n + j^2)` for `j` Jacobi edges.
pub fn vertex_type(s: &Sphere, d: &Dtp) -> VertexType {
    let types = edge_types(s, d);
    let cyc: Vec<u8> = d
        .rays_clockwise()
        .iter()
        .map(|&(_, v)| types[v as usize])
        .filter(|t| t.is_jacobi())
        .map(EdgeType::k)
        .collect();
    VertexType::canonical(&cyc)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn canonical_cyclic_lists() {
        assert_eq!(VertexType::canonical(&[2, 0]).to_string(), "(0,2)");
        assert_eq!(VertexType::canonical(&[2, 0, 3, 2]).0, vec![0, 2, 2, 3]);
        assert_eq!(
            VertexType::canonical(&[2, 0, 2, 3]),
            VertexType::canonical(&[3, 2, 0, 2])
        );
        assert_eq!(VertexType::canonical(&[]).to_string(), "()");
    }

    #[test]
    fn octahedron_example_of_the_thesis_figure() {
        // Octahedron: 0-5, 1-3, 2-4 are the non-edges (antipodal pairs).
        let tris = [
            [0, 1, 2],
            [0, 2, 3],
            [0, 3, 4],
            [0, 4, 1],
            [5, 2, 1],
            [5, 3, 2],
            [5, 4, 3],
            [5, 1, 4],
        ];
        let s = Sphere::from_triangles(6, &tris).unwrap();
        // Every vertex on one side of all others' lines only if rays fit in a
        // half-plane; here the word v0 v1 v2 v3 v4 v5 puts them all in one half-plane.
        let d = Dtp::from_positions(vec![0, 1, 2, 3, 4, 5]).unwrap();
        let t = edge_types(&s, &d);
        // v0's neighbours 1,2,3,4 are all clockwise of v0 within the half-turn.
        assert_eq!(t[0], EdgeType::Definite);
        assert_eq!(t[5], EdgeType::Definite);
    }
}

#[cfg(test)]
mod label_tests {
    use super::*;

    #[test]
    fn boundary_labels_round_trip_and_never_meet_interior_types() {
        for j in 0..BOUNDARY_LABEL {
            let l = boundary_label(j);
            assert_eq!(boundary_type_of_label(l), Some(j));
            assert_eq!(parse_label(&label_text(l)), Some(l));
        }
        for k in 0..=crate::predict::MAX_TYPE as u8 {
            assert_eq!(boundary_type_of_label(k), None);
            assert_eq!(parse_label(&label_text(k)), Some(k));
        }
        assert_eq!(label_text(boundary_label(2)), "b2");
        assert_eq!(parse_label("b128"), None);
        assert_eq!(parse_label("200"), None);
    }
}
