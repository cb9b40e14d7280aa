//! Edge neighbourhoods (thesis §7.2, §8.1.2, §8.2.3; THEORY §2).
//!
//! An indefinite edge of type `k` has `2k` exit points; above it the components
//! are the cycles of `A ∪ O`, below it those of `B ∪ O` (pair swap, Lemma 7.3),
//! and at the edge a single singular component holds every exit point. The walk
//! around a point of the edge reads `R_above, J, R_below, J'`, every regular node
//! joined to both singular nodes. So the class of `O` is the unordered pair
//! `{#cycles(A ∪ O), #cycles(B ∪ O)}`, and `O` is orientable iff it joins odd to
//! even exit points.

use rayon::prelude::*;

use super::cycle_dfs::{dfs_from, Tracker};
use super::tally::{pairs_of, Example, Tally};
use crate::fiber::edge::{inner_above, inner_below};
use crate::pairing::{count_cycles, dihedral, for_each_matching_orbit, matchings_count};
use crate::signature::{JacobiRegion, RawSignature, RegularRegion};

/// The signature graph of an edge of type `k` with `above` and `below` sheets.
/// For `k = 0` (definite) pass `above = 1, below = 0`.
pub fn edge_signature(k: u8, above: u32, below: u32) -> RawSignature {
    let region = |n: u32| RegularRegion { left: vec![0; n as usize], right: vec![0; n as usize] };
    RawSignature {
        regular: vec![region(above), region(below)],
        jacobi: vec![JacobiRegion { label: k, nodes: 1, singular: 0 }, JacobiRegion { label: k, nodes: 1, singular: 0 }],
    }
}

/// Outer pairings of a type-`k` edge by `(above, below, orientable)`: how many,
/// and the lexicographically first one.
pub type EdgeCounts = std::collections::BTreeMap<(u32, u32, bool), (u64, Vec<u8>)>;

/// Whether an edge's outer pairing is orientable: it joins odd to even exit
/// points (THEORY §2, inner arcs join consecutive ones).
pub fn edge_orientable(o: &[u8]) -> bool {
    (0..o.len()).all(|x| x % 2 != o[x] as usize % 2)
}

/// Counts every outer pairing of a type-`k` edge (`k >= 1`) by depth-first search
/// with incremental cycle tracking, in parallel over the partner of exit point 0.
///
/// Complexity: O((2k − 1)!!) with a small constant; k = 10 has 6.5·10⁸ pairings.
pub fn count_pairings(k: usize) -> EdgeCounts {
    let q = 2 * k;
    let (a, b) = (inner_above(k), inner_below(k));
    let tags = vec![1u8; q];
    let slots = (q + 1) * (q + 1) * 2;
    // Per partner of exit 0: counts per slot and the first pairing of each slot.
    type PerFirst = (Vec<u64>, Vec<Option<Vec<u8>>>);
    let per_first: Vec<PerFirst> = (1..q as u8)
        .into_par_iter()
        .map(|first| {
            let mut tr = [Tracker::new(&a, &tags), Tracker::new(&b, &tags)];
            let mut count = vec![0u64; slots];
            let mut example: Vec<Option<Vec<u8>>> = vec![None; slots];
            dfs_from(q, first, &mut tr, &mut |t, o| {
                let (ca, cb) = (t[0].closed[1] as usize, t[1].closed[1] as usize);
                let i = (ca * (q + 1) + cb) * 2 + usize::from(edge_orientable(o));
                count[i] += 1;
                // DFS order is lexicographic, so the first hit is the smallest.
                if example[i].is_none() {
                    example[i] = Some(o.to_vec());
                }
            });
            (count, example)
        })
        .collect();
    let mut counts = EdgeCounts::new();
    for (count, example) in per_first {
        for i in 0..slots {
            if count[i] == 0 {
                continue;
            }
            let key = ((i / 2 / (q + 1)) as u32, ((i / 2) % (q + 1)) as u32, i % 2 == 1);
            let ex = example[i].clone().unwrap_or_default();
            let e = counts.entry(key).or_insert((0, ex));
            e.0 += count[i];
        }
    }
    counts
}

/// Class counts keyed by the unordered sheet pair: `(min, max, orientable)`.
pub type UnorderedCounts = std::collections::BTreeMap<(u32, u32, bool), u64>;

/// Folds [`EdgeCounts`] into [`UnorderedCounts`].
pub fn unordered(counts: &EdgeCounts) -> UnorderedCounts {
    let mut u = UnorderedCounts::new();
    for (&(a, b, o), (c, _)) in counts {
        *u.entry((a.min(b), a.max(b), o)).or_default() += c;
    }
    u
}

/// Counts by enumerating one pairing per orbit of the dihedral group of order
/// `4k` (rotations and reflections of the exit points), weighted by orbit size.
///
/// This is a second, independent computation of the class counts of
/// [`count_pairings`]: it relies on the class `{#cycles(A ∪ O), #cycles(B ∪ O)}`
/// and orientability being invariant under the group (a rotation by one swaps `A`
/// and `B`; reflections map each to itself or the other). Also returns the
/// orbit–stabiliser sum (which must be `(2k − 1)!!`) and the number of orbits.
pub fn count_pairings_by_orbits(k: usize) -> (UnorderedCounts, u64, u64) {
    let q = 2 * k;
    let (a, b) = (inner_above(k), inner_below(k));
    let g = dihedral(q);
    let mut counts = UnorderedCounts::new();
    let (mut sum, mut orbits) = (0u64, 0u64);
    for_each_matching_orbit(q, &g, |o, size| {
        let (ca, cb) = (count_cycles(&a, o), count_cycles(&b, o));
        *counts.entry((ca.min(cb), ca.max(cb), edge_orientable(o))).or_default() += size;
        sum += size;
        orbits += 1;
    });
    (counts, sum, orbits)
}

/// Certificate data of one edge type.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EdgeCertificate {
    /// The type `k`.
    pub k: u8,
    /// `(2k − 1)!!`, the number of outer pairings.
    pub pairings: u64,
    /// Orbits of the dihedral group and their orbit–stabiliser sum, when computed.
    pub orbits: Option<(u64, u64)>,
}

/// Largest `k` for which the orbit enumeration is run as a cross-check.
pub const ORBIT_CHECK_MAX_K: usize = 6;

/// Tallies all classes of edges of type `k` (0 definite, or `k >= 2`).
pub fn tally_edges(k: usize, tally: &mut Tally) -> crate::Result<EdgeCertificate> {
    if k == 0 {
        tally.add(edge_signature(0, 1, 0), 1, true, || Example {
            domain: "definite edge".into(),
            range: String::new(),
            pairing: Vec::new(),
        });
        return Ok(EdgeCertificate { k: 0, pairings: 1, orbits: None });
    }
    let counts = count_pairings(k);
    let total: u64 = counts.values().map(|c| c.0).sum();
    if total != matchings_count(2 * k) {
        return Err(crate::Error::Internal(format!("edge k={k}: {total} pairings counted")));
    }
    let mut orbits = None;
    if k <= ORBIT_CHECK_MAX_K {
        let (by_orbits, sum, n_orbits) = count_pairings_by_orbits(k);
        if by_orbits != unordered(&counts) || sum != total {
            return Err(crate::Error::Internal(format!("edge k={k}: orbit enumeration disagrees")));
        }
        orbits = Some((n_orbits, sum));
    }
    for (&(above, below, orientable), (w, example)) in &counts {
        tally.add(edge_signature(k as u8, above, below), *w, orientable, || Example {
            domain: format!("edge type {k}"),
            range: String::new(),
            pairing: pairs_of(example),
        });
    }
    Ok(EdgeCertificate { k: k as u8, pairings: total, orbits })
}
