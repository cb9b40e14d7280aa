//! Interior edges whose outer fiber reaches the boundary (THEORY §9.1; thesis
//! §11.3; proofs/boundary.md, Lemmas B2–B4 and Theorem B5).
//!
//! An edge of type `k` has exit points `0 … 2k−1` and the inner matchings `A`
//! (above) and `B` (below) of the pair swap (THEORY §2). On a mesh with boundary
//! the outer structure `O` is a *partial pairing*, a point sent to `∂M` being its
//! own partner (Lemma B1). Above, the components are those of the graph `A ∪ O`:
//! cycles (circles) and paths whose two ends are points sent to `∂M` (arcs); below
//! those of `B ∪ O`; at the edge one singular component through every exit point,
//! an arc iff some point goes to `∂M`. With `2h` points sent to `∂M` there are `h`
//! arcs on each side (Lemma B2), so the marked signature graph is that of THEORY §2
//! with `c_A + h` sheets above, `h` of them arcs, and `c_B + h` below (Decided (a)).
//! Only exit–exit pairs constrain orientability (Lemma B3), and the dihedral group
//! of the exit points acts on partial pairings preserving the class (Lemma B4).

use std::collections::BTreeMap;

use crate::error::{Error, Result};
use crate::fiber::edge::{inner_above, inner_below};
use crate::pairing::{dihedral, for_each_partial_matching_orbit, matchings_count, partial_matchings_count};
use crate::signature::{JacobiRegion, MarkedSignature, RawSignature, RegularRegion};

/// The components of one side: `circles` cycles and `arcs` paths.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Side {
    pub circles: u32,
    pub arcs: u32,
}

/// Components of `inner ∪ O` for a perfect matching `inner` and a partial pairing
/// `O` (fixed points go to `∂M`): every point has one `inner` edge and at most one
/// `O` edge, so the components are cycles and paths ending at fixed points.
pub fn side(inner: &[u8], o: &[u8]) -> Side {
    let n = o.len();
    let mut seen = vec![false; n];
    let mut s = Side { circles: 0, arcs: 0 };
    // Paths first, each walked from one of its two fixed ends.
    for start in 0..n {
        if o[start] as usize != start || seen[start] {
            continue;
        }
        s.arcs += 1;
        let mut x = start;
        loop {
            seen[x] = true;
            let y = inner[x] as usize;
            seen[y] = true;
            if o[y] as usize == y {
                break;
            }
            x = o[y] as usize;
        }
    }
    for start in 0..n {
        if seen[start] {
            continue;
        }
        s.circles += 1;
        let mut x = start;
        loop {
            seen[x] = true;
            let y = inner[x] as usize;
            seen[y] = true;
            x = o[y] as usize;
            if x == start {
                break;
            }
        }
    }
    s
}

/// What a partial pairing of a type-`k` edge gives: the two sides, in the order
/// above (`A ∪ O`), below (`B ∪ O`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct EdgeBoundary {
    pub above: Side,
    pub below: Side,
}

impl EdgeBoundary {
    /// The class up to the dihedral symmetry, which may exchange above and below
    /// (Lemma B4): `(smaller circle count, larger circle count, arcs per side)`.
    pub fn class(&self) -> (u32, u32, u32) {
        let (a, b) = (self.above.circles, self.below.circles);
        (a.min(b), a.max(b), self.above.arcs)
    }
}

/// Checks that `o` is a partial pairing (an involution) of `2k` exit points.
pub fn check_partial_pairing(k: usize, o: &[u8]) -> Result<()> {
    if o.len() != 2 * k {
        return Err(Error::Input(format!("an edge of type {k} has {} exit points, not {}", 2 * k, o.len())));
    }
    for (x, &y) in o.iter().enumerate() {
        if y as usize >= o.len() || o[y as usize] as usize != x {
            return Err(Error::Input(format!("exit point {x}: partner {y} is not paired back")));
        }
    }
    Ok(())
}

/// Evaluates a partial pairing `o` of a type-`k` edge (`k >= 1`). O(k).
pub fn evaluate(k: usize, o: &[u8]) -> Result<EdgeBoundary> {
    check_partial_pairing(k, o)?;
    Ok(EdgeBoundary { above: side(&inner_above(k), o), below: side(&inner_below(k), o) })
}

/// Lemma B3: a partial pairing is orientable iff every exit–exit pair joins an
/// even to an odd exit point; points sent to `∂M` impose nothing.
pub fn orientable(o: &[u8]) -> bool {
    (0..o.len()).all(|x| o[x] as usize == x || x % 2 != o[x] as usize % 2)
}

/// The marked signature graph of a type-`k` edge (walk `R_above, J, R_below, J'`
/// as [`super::edge::edge_signature`]): in each regular region the circles, then
/// the arcs, every node linked to both singular nodes; the singular node is an arc
/// iff the sides have arcs.
pub fn signature(k: u8, e: &EdgeBoundary) -> MarkedSignature {
    edge_like_signature(k, e, e.above.arcs > 0)
}

/// The marked graph of an edge-like neighbourhood (walk `R_above, J, R_below, J'`,
/// one singular node per Jacobi region, every regular node linked to both): the
/// interior edge of [`signature`] and the boundary edge of
/// [`super::boundary_edge`], whose singular node lies on `∂M` (`singular_arc`).
pub fn edge_like_signature(label: u8, e: &EdgeBoundary, singular_arc: bool) -> MarkedSignature {
    let region = |s: &Side| {
        let n = (s.circles + s.arcs) as usize;
        RegularRegion { left: vec![0; n], right: vec![0; n] }
    };
    let marks = |s: &Side| {
        let mut v = vec![false; s.circles as usize];
        v.resize((s.circles + s.arcs) as usize, true);
        v
    };
    MarkedSignature {
        graph: RawSignature {
            regular: vec![region(&e.above), region(&e.below)],
            jacobi: vec![JacobiRegion { label, nodes: 1, singular: 0 }; 2],
        },
        regular_arcs: vec![marks(&e.above), marks(&e.below)],
        jacobi_arcs: vec![vec![singular_arc]; 2],
    }
}

/// How many partial pairings give one class, by orientability, and the smallest
/// orbit representative giving it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ClassCount {
    pub orientable: u64,
    pub non_orientable: u64,
    pub example: Vec<u8>,
}

/// The counting certificate of one type (THEORY §6).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Certificate {
    pub k: u32,
    /// `T(2k)`, the partial pairings (Lemma B1).
    pub partial_pairings: u64,
    /// Of them, `(2k − 1)!!` perfect pairings (closed-mesh classes, THEORY §2).
    pub perfect: u64,
    /// Order of the dihedral group, number of orbits, orbit–stabiliser sum.
    pub group_order: u64,
    pub orbits: u64,
    pub orbit_sum: u64,
}

/// The classes of type `k` with at least one point sent to `∂M`, keyed by
/// [`EdgeBoundary::class`].
pub type Classes = BTreeMap<(u32, u32, u32), ClassCount>;

/// Largest type enumerated: `T(2k)` pairings are listed, 4.6·10⁷ at `k = 8`.
pub const MAX_K: usize = 9;

/// Enumerates the partial pairings of a type-`k` edge (`2 <= k <= MAX_K`) one per
/// orbit of the dihedral group of order `4k`, weighted by orbit size, and tallies
/// those with a point sent to `∂M` by class. The orbit sum must equal `T(2k)` and
/// the weight of the perfect pairings `(2k − 1)!!`; both are checked.
///
/// Complexity: O(T(2k) · 4k · 2k) in the worst case (the orbit test stops at the
/// first smaller image).
pub fn enumerate(k: usize) -> Result<(Classes, Certificate)> {
    if !(2..=MAX_K).contains(&k) {
        return Err(Error::Input(format!("edge types with boundary pairings are enumerated for 2 <= k <= {MAX_K}")));
    }
    let q = 2 * k;
    let (a, b) = (inner_above(k), inner_below(k));
    let group = dihedral(q);
    let mut classes = Classes::new();
    let (mut orbits, mut sum, mut perfect) = (0u64, 0u64, 0u64);
    for_each_partial_matching_orbit(q, &group, |o, size| {
        orbits += 1;
        sum += size;
        if (0..q).all(|x| o[x] as usize != x) {
            perfect += size;
            return;
        }
        let e = EdgeBoundary { above: side(&a, o), below: side(&b, o) };
        let c = classes.entry(e.class()).or_insert_with(|| ClassCount {
            orientable: 0,
            non_orientable: 0,
            example: o.to_vec(),
        });
        if orientable(o) {
            c.orientable += size;
        } else {
            c.non_orientable += size;
        }
    });
    let total = partial_matchings_count(q).ok_or_else(|| Error::Internal("T(2k) overflows".into()))?;
    if sum != total || perfect != matchings_count(q) {
        return Err(Error::Internal(format!(
            "edge k={k}: orbit sum {sum} (want {total}), perfect weight {perfect} (want {})",
            matchings_count(q)
        )));
    }
    let cert = Certificate {
        k: k as u32,
        partial_pairings: total,
        perfect,
        group_order: group.len() as u64,
        orbits,
        orbit_sum: sum,
    };
    Ok((classes, cert))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_four_points_to_the_boundary_by_hand() {
        // THEORY §9.1: k = 2, every exit point to B gives two arcs above and below.
        let e = evaluate(2, &[0, 1, 2, 3]).unwrap();
        assert_eq!(e.above, Side { circles: 0, arcs: 2 });
        assert_eq!(e.below, Side { circles: 0, arcs: 2 });
        // {(0,B),(1,B),(2,3)}: above 0-1 is an arc, 2-3 a circle; below 1-2-3-0 one arc.
        let e = evaluate(2, &[0, 1, 3, 2]).unwrap();
        assert_eq!((e.above, e.below), (Side { circles: 1, arcs: 1 }, Side { circles: 0, arcs: 1 }));
        assert!(orientable(&[0, 1, 3, 2]));
        assert!(!orientable(&[2, 1, 0, 3]));
        assert!(evaluate(2, &[1, 2, 0, 3]).is_err());
    }
}
