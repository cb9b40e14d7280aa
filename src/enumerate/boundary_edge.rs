//! Edges lying in `∂M` (proofs/boundary.md, "Boundary edges", Lemmas B7–B8;
//! THEORY §9.1).
//!
//! A boundary edge with `j ≠ 1` exit points (its link path changes side `j` times)
//! is a Jacobi edge of the boundary: `j = 0` and even `j` are folds of `F|∂M`. The
//! star fiber on each side is [`crate::fiber::boundary_edge::sides`]; with an
//! outer partial pairing `O` of the `j` exit points the components of a side are
//! those of `inner ∪ O` ([`crate::pairing::open_components`]: cycles are circles,
//! paths arcs) plus the side's free arcs. At the edge the fiber passes through a
//! point of `ab ⊂ ∂M`, so the singular node is an arc; the walk is that of an
//! interior edge (`R_above, J, R_below, J'`, Jacobi label
//! [`crate::jacobi::boundary_label`]`(j)`), so the graph is
//! [`super::edge_boundary::edge_like_signature`].

use std::collections::BTreeMap;

use super::edge_boundary::{edge_like_signature, EdgeBoundary, Side};
use crate::error::{Error, Result};
use crate::fiber::boundary_edge::{sides, SideMatching};
use crate::jacobi::boundary_label;
use crate::pairing::{for_each_partial_matching_orbit, open_components, partial_matchings_count};
use crate::signature::MarkedSignature;

/// Largest boundary edge type the engine predicts for (labels hold `j < 0x80`).
pub const MAX_J: usize = 127;

/// The circles and arcs of one side with outer partial pairing `o`.
pub fn side(inner: &SideMatching, o: &[u8]) -> Side {
    let (_, arc) = open_components(&inner.partner, o);
    let arcs = arc.iter().filter(|&&a| a).count() as u32;
    Side { circles: arc.len() as u32 - arcs, arcs: arcs + inner.free_arcs }
}

/// Checks that `o` is a partial pairing (an involution) of `j` exit points.
fn check(j: usize, o: &[u8]) -> Result<()> {
    if j > MAX_J {
        return Err(Error::Input(format!("boundary edge type {j} is beyond what the engine predicts (at most {MAX_J})")));
    }
    if o.len() != j {
        return Err(Error::Input(format!("a boundary edge of type {j} has {j} exit points, not {}", o.len())));
    }
    for (x, &y) in o.iter().enumerate() {
        if y as usize >= j || o[y as usize] as usize != x {
            return Err(Error::Input(format!("exit point {x}: partner {y} is not paired back")));
        }
    }
    Ok(())
}

/// The two sides of a boundary edge of type `j` (`v_0` above iff `first_above`)
/// with outer partial pairing `o`. O(j).
pub fn evaluate(j: usize, first_above: bool, o: &[u8]) -> Result<EdgeBoundary> {
    check(j, o)?;
    let [a, b] = sides(j, first_above);
    Ok(EdgeBoundary { above: side(&a, o), below: side(&b, o) })
}

/// Orientability (Lemma B8): inner arcs join consecutive exit points, so in and
/// out alternate along the path and an exit–exit pair of `o` must join an even to
/// an odd exit point; points sent to `∂M` impose nothing.
pub fn orientable(o: &[u8]) -> bool {
    super::edge_boundary::orientable(o)
}

/// The marked signature graph of a boundary edge of type `j`; `None` when `j = 1`
/// (regular: the one component's end slides along `∂M`).
pub fn signature(j: usize, e: &EdgeBoundary) -> Option<MarkedSignature> {
    (j != 1).then(|| edge_like_signature(boundary_label(j as u8), e, true))
}

/// The classes of one type: canonical marked text → (orientable, non-orientable)
/// weights and a smallest representative pairing.
pub type Classes = BTreeMap<String, (u64, u64, Vec<u8>)>;

/// The counting certificate of one type.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Certificate {
    pub j: u32,
    /// `T(j)`, the partial pairings of the exit points (Lemma B1).
    pub partial_pairings: u64,
    /// Order of the group (the path reversal when `j` is even, else trivial),
    /// orbits and their weighted sum, which must equal `T(j)`.
    pub group_order: u64,
    pub orbits: u64,
    pub orbit_sum: u64,
}

/// Largest type enumerated (`T(14)` = 2.4·10⁶ pairings).
pub const MAX_ENUMERATED: usize = 14;

/// Every class of a boundary edge of type `j` (`j ≠ 1`, `j ≤ MAX_ENUMERATED`), by
/// orbits of the outer partial pairings under the symmetries of the path. With
/// `v_0` above without loss of generality: exchanging the sides is the walk's
/// rotation by one step, under which canonical graphs are invariant. Reversing the
/// path keeps the sides of its ends when `j` is even (then both are on `v_0`'s
/// side) and is a symmetry of the star; when `j` is odd it exchanges them, so only
/// the identity is used. The orbit sum is checked against `T(j)`.
pub fn enumerate(j: usize) -> Result<(Classes, Certificate)> {
    if j == 1 || j > MAX_ENUMERATED {
        return Err(Error::Input(format!("boundary edges are enumerated for j = 0 and 2 <= j <= {MAX_ENUMERATED}")));
    }
    let [a, b] = sides(j, true);
    let mut group = vec![(0..j as u8).collect::<Vec<u8>>()];
    if j % 2 == 0 && j > 0 {
        group.push((0..j as u8).rev().collect());
    }
    let mut classes = Classes::new();
    let (mut orbits, mut sum) = (0u64, 0u64);
    let mut failure = None;
    for_each_partial_matching_orbit(j, &group, |o, size| {
        orbits += 1;
        sum += size;
        let e = EdgeBoundary { above: side(&a, o), below: side(&b, o) };
        let sig = signature(j, &e).expect("j != 1");
        match sig.canonical() {
            Ok(c) => {
                let entry = classes.entry(c.to_text()).or_insert_with(|| (0, 0, o.to_vec()));
                if orientable(o) {
                    entry.0 += size;
                } else {
                    entry.1 += size;
                }
            }
            Err(m) => failure = Some(m),
        }
    });
    if let Some(m) = failure {
        return Err(Error::Internal(format!("boundary edge j={j}: marked graph {m}")));
    }
    let total = partial_matchings_count(j).ok_or_else(|| Error::Internal("T(j) overflows".into()))?;
    if sum != total {
        return Err(Error::Internal(format!("boundary edge j={j}: orbit sum {sum}, want T(j) = {total}")));
    }
    Ok((classes, Certificate { j: j as u32, partial_pairings: total, group_order: group.len() as u64, orbits, orbit_sum: sum }))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_fold_with_nothing_to_pair_is_an_arc_born_on_one_side() {
        let e = evaluate(0, true, &[]).unwrap();
        assert_eq!(e.above, Side { circles: 0, arcs: 1 });
        assert_eq!(e.below, Side { circles: 0, arcs: 0 });
        let g = signature(0, &e).unwrap();
        g.validate().unwrap();
        // The canonical form starts at the empty side.
        assert_eq!(g.canonical().unwrap().to_text(), "R[] Jb0:1*0 R[0-0*] Jb0:1*0");
    }

    #[test]
    fn j2_joined_outside_is_an_arc_above_and_a_circle_below() {
        // v_0 above: above p_0 and p_1 end on ∂M; O joins them: one arc through both.
        let e = evaluate(2, true, &[1, 0]).unwrap();
        assert_eq!((e.above, e.below), (Side { circles: 0, arcs: 1 }, Side { circles: 1, arcs: 0 }));
        // Both to ∂M: two arcs above, one below.
        let e = evaluate(2, true, &[0, 1]).unwrap();
        assert_eq!((e.above, e.below), (Side { circles: 0, arcs: 2 }, Side { circles: 0, arcs: 1 }));
        assert!(signature(1, &evaluate(1, true, &[0]).unwrap()).is_none());
    }

    #[test]
    fn the_enumeration_certifies_its_orbits() {
        for j in [0usize, 2, 3, 4, 5, 6, 7, 8] {
            let (classes, cert) = enumerate(j).unwrap();
            assert_eq!(cert.orbit_sum, cert.partial_pairings);
            let weight: u64 = classes.values().map(|c| c.0 + c.1).sum();
            assert_eq!(weight, cert.partial_pairings);
        }
    }
}
