//! Crossings of two Jacobi edges in the range (thesis §8.1.3, Fig. 9.4; THEORY §3).
//!
//! Edges `e1` (type `k`, exit points `0..2k`) and `e2` (type `m`, exit points
//! `2k..2k+2m`) cross at `p`. Put `e1` horizontal and `e2` vertical; the walk runs
//! clockwise through the quadrants `(s1, s2)`:
//!
//! `R0 = (a,a), J0 = e1 (s2=a), R1 = (b,a), J1 = e2 (s1=b), R2 = (b,b), J2 = e1 (s2=b),
//!  R3 = (a,b), J3 = e2 (s1=a)` with `a` = above, `b` = below.
//!
//! In quadrant `(s1, s2)` the components are the cycles of `M1(s1) ∪ M2(s2) ∪ O`
//! (`M(a) = A`, `M(b) = B`, the pair swap of each edge). A cycle touches `e1` only,
//! `e2` only, or both. At a Jacobi region on `e1` all of `e1`'s exit points lie in
//! one singular component, which absorbs every cycle touching `e1`; the cycles
//! touching only `e2` pass through unchanged (they are cycles of `M2(s2) ∪ O`, the
//! same on both sides). So the signature graph is determined by
//! `x(s1)` (cycles of e1 only), `y(s2)` (e2 only) and `z(s1, s2)` (both).
//!
//! **Decision** (THEORY §3 [decide]): the fiber over `p` is one point of the Reeb
//! space only if some outer arc joins an exit point of `e1` to one of `e2`;
//! otherwise the two edges' singular fibers are separate points and the crossing
//! is no singularity of the Reeb space. Such *separated* crossings are counted in
//! the certificate but are not catalogue entries.

use std::collections::HashMap;

use rayon::prelude::*;

use super::cycle_dfs::{dfs_from, Tracker};
use super::tally::{pairs_of, Example, Tally};
use crate::fiber::edge::{inner_above, inner_below};
use super::fxhash::FxBuild;
use crate::pairing::{close_group, dihedral, for_each_matching_orbit, matchings_count};
use crate::signature::{JacobiRegion, RawSignature, RegularRegion};

/// Cycle counts of one outer pairing: `x[s1]`, `y[s2]`, `z[quadrant]` with
/// quadrants in walk order `(a,a), (b,a), (b,b), (a,b)`; side index 0 = above.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct CrossingCounts {
    pub x: [u8; 2],
    pub y: [u8; 2],
    pub z: [u8; 4],
}

/// Quadrants in walk order as `(s1, s2)`, 0 = above.
pub const QUADRANTS: [(usize, usize); 4] = [(0, 0), (1, 0), (1, 1), (0, 1)];

impl CrossingCounts {
    /// Whether some outer arc joins the two edges (every quadrant has a mixed cycle).
    pub fn connected(&self) -> bool {
        self.z[0] > 0
    }
}

/// The signature graph of a crossing of types `k` (e1) and `m` (e2).
pub fn crossing_signature(k: u8, m: u8, c: &CrossingCounts) -> RawSignature {
    // Jacobi regions: J0 = e1 (s2=a), J1 = e2 (s1=b), J2 = e1 (s2=b), J3 = e2 (s1=a).
    // Node 0 is the singular component; nodes 1.. are passing cycles.
    let jacobi = vec![
        JacobiRegion { label: k, nodes: 1 + c.y[0] as u32 , singular: 0 },
        JacobiRegion { label: m, nodes: 1 + c.x[1] as u32 , singular: 0 },
        JacobiRegion { label: k, nodes: 1 + c.y[1] as u32 , singular: 0 },
        JacobiRegion { label: m, nodes: 1 + c.x[0] as u32 , singular: 0 },
    ];
    let mut regular = Vec::with_capacity(4);
    for (i, &(s1, s2)) in QUADRANTS.iter().enumerate() {
        let (mut left, mut right) = (Vec::new(), Vec::new());
        // Left of R_i is J_{i-1}; J on e2 for i = 0, 2 and on e1 for i = 1, 3.
        let left_is_e2 = i % 2 == 0;
        for j in 0..c.x[s1] as u32 {
            // e1-only: absorbed at e1, passes through at e2.
            if left_is_e2 {
                left.push(1 + j);
                right.push(0);
            } else {
                left.push(0);
                right.push(1 + j);
            }
        }
        for j in 0..c.y[s2] as u32 {
            if left_is_e2 {
                left.push(0);
                right.push(1 + j);
            } else {
                left.push(1 + j);
                right.push(0);
            }
        }
        for _ in 0..c.z[i] {
            left.push(0);
            right.push(0);
        }
        regular.push(RegularRegion { left, right });
    }
    RawSignature { regular, jacobi }
}

fn tags(k: usize, m: usize) -> Vec<u8> {
    (0..2 * k + 2 * m).map(|x| if x < 2 * k { 1 } else { 2 }).collect()
}

/// Inner matching of quadrant `(s1, s2)` on all `2k + 2m` exit points.
fn quadrant_inner(k: usize, m: usize, s1: usize, s2: usize) -> Vec<u8> {
    let m1 = if s1 == 0 { inner_above(k) } else { inner_below(k) };
    let m2 = if s2 == 0 { inner_above(m) } else { inner_below(m) };
    m1.into_iter().chain(m2.into_iter().map(|y| y + 2 * k as u8)).collect()
}

/// Orientability of `O` (THEORY §3): each edge's exit points alternate in sign; `O`
/// is orientable iff for some relative phase every pair joins opposite signs.
pub fn crossing_orientable(k: usize, o: &[u8]) -> bool {
    let q1 = 2 * k;
    let mut phase_ok = [true, true];
    for x in 0..o.len() {
        let y = o[x] as usize;
        let (px, py) = (x % 2, y % 2);
        match (x < q1, y < q1) {
            (true, true) | (false, false) => {
                if px == py {
                    return false;
                }
            }
            _ => {
                // Phase φ flips the signs of e2's points.
                phase_ok[0] &= px != py;
                phase_ok[1] &= px == py;
            }
        }
    }
    phase_ok[0] || phase_ok[1]
}

/// Counts of one `O`, computed directly (no incremental state).
pub fn counts_direct(k: usize, m: usize, o: &[u8]) -> CrossingCounts {
    let t = tags(k, m);
    let mut c = CrossingCounts { x: [0; 2], y: [0; 2], z: [0; 4] };
    for (i, &(s1, s2)) in QUADRANTS.iter().enumerate() {
        let inner = quadrant_inner(k, m, s1, s2);
        let mut seen = vec![false; o.len()];
        let (mut xs, mut ys) = (0u8, 0u8);
        for s in 0..o.len() {
            if seen[s] {
                continue;
            }
            let mut tag = 0;
            let mut x = s;
            loop {
                seen[x] = true;
                tag |= t[x];
                let y = inner[x] as usize;
                seen[y] = true;
                tag |= t[y];
                x = o[y] as usize;
                if x == s {
                    break;
                }
            }
            match tag {
                1 => xs += 1,
                2 => ys += 1,
                _ => c.z[i] += 1,
            }
        }
        c.x[s1] = xs;
        c.y[s2] = ys;
    }
    c
}

/// Per-class results of a crossing enumeration.
pub type CrossingTable = HashMap<(CrossingCounts, bool), (u64, Vec<u8>)>;

/// Enumerates all `(2k + 2m − 1)!!` outer pairings by DFS with incremental cycle
/// tracking (four trackers, one per quadrant), in parallel over the partner of 0.
pub fn count_pairings(k: usize, m: usize) -> CrossingTable {
    let q = 2 * k + 2 * m;
    let t = tags(k, m);
    let inners: Vec<Vec<u8>> = QUADRANTS.iter().map(|&(s1, s2)| quadrant_inner(k, m, s1, s2)).collect();
    let parts: Vec<CrossingTable> = (1..q as u8)
        .into_par_iter()
        .map(|first| {
            let mut tr: Vec<Tracker> = inners.iter().map(|inn| Tracker::new(inn, &t)).collect();
            // Leaves are counted under a packed key (5 bits per count, one for
            // orientability) with a fast hash; the table is unpacked afterwards.
            let mut packed: HashMap<u64, (u64, Vec<u8>), FxBuild> = HashMap::default();
            dfs_from(q, first, &mut tr, &mut |tr, o| {
                let fields = [
                    tr[0].closed[1],
                    tr[1].closed[1],
                    tr[0].closed[2],
                    tr[2].closed[2],
                    tr[0].closed[3],
                    tr[1].closed[3],
                    tr[2].closed[3],
                    tr[3].closed[3],
                ];
                let mut key = u64::from(crossing_orientable(k, o));
                for f in fields {
                    key = (key << 5) | f as u64;
                }
                packed.entry(key).or_insert_with(|| (0, o.to_vec())).0 += 1;
            });
            packed
                .into_iter()
                .map(|(key, v)| {
                    let f = |i: u32| ((key >> (5 * (7 - i))) & 31) as u8;
                    let c = CrossingCounts { x: [f(0), f(1)], y: [f(2), f(3)], z: [f(4), f(5), f(6), f(7)] };
                    ((c, key >> 40 == 1), v)
                })
                .collect()
        })
        .collect();
    let mut all = CrossingTable::new();
    for part in parts {
        for (key, (n, ex)) in part {
            let e = all.entry(key).or_insert((0, ex.clone()));
            e.0 += n;
            if ex < e.1 {
                e.1 = ex;
            }
        }
    }
    all
}

/// The symmetry group of a crossing acting on exit points: `D_2k × D_2m`, and the
/// swap of the two edges when `k = m` (THEORY §3).
pub fn crossing_group(k: usize, m: usize) -> Vec<Vec<u8>> {
    let q1 = 2 * k;
    let q = q1 + 2 * m;
    let mut gens: Vec<Vec<u8>> = Vec::new();
    for g in dihedral(q1) {
        gens.push(g.iter().copied().chain(q1 as u8..q as u8).collect());
    }
    for g in dihedral(2 * m) {
        gens.push((0..q1 as u8).chain(g.iter().map(|&y| y + q1 as u8)).collect());
    }
    if k == m {
        gens.push((0..q as u8).map(|x| if (x as usize) < q1 { x + q1 as u8 } else { x - q1 as u8 }).collect());
    }
    close_group(q, &gens)
}

/// Certificate data for one pair of types.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CrossingCertificate {
    pub k: u8,
    pub m: u8,
    /// `(2k + 2m − 1)!!`.
    pub pairings: u64,
    /// Pairings with no arc between the edges (not a Reeb space singularity).
    pub separated: u64,
    /// Group order, orbits and orbit–stabiliser sum, when the orbit check ran.
    pub orbits: Option<(u64, u64, u64)>,
}

/// Largest number of exit points for which the orbit enumeration cross-check runs.
pub const ORBIT_CHECK_MAX_POINTS: usize = 12;

/// Tallies the crossing classes of types `k <= m` (both `>= 2`).
pub fn tally_crossings(k: usize, m: usize, tally: &mut Tally) -> crate::Result<CrossingCertificate> {
    let q = 2 * k + 2 * m;
    let table = count_pairings(k, m);
    let total: u64 = table.values().map(|v| v.0).sum();
    if total != matchings_count(q) {
        return Err(crate::Error::Internal(format!("crossing {k},{m}: {total} pairings counted")));
    }
    let mut separated = 0;
    let mut mine = Tally::new();
    let mut entries: Vec<_> = table.into_iter().collect();
    entries.sort();
    for ((c, orientable), (n, example)) in entries {
        if !c.connected() {
            separated += n;
            continue;
        }
        mine.add(crossing_signature(k as u8, m as u8, &c), n, orientable, || Example {
            domain: format!("crossing of edge types {k} and {m}"),
            range: String::new(),
            pairing: pairs_of(&example),
        });
    }
    let mut orbits = None;
    if q <= ORBIT_CHECK_MAX_POINTS {
        let g = crossing_group(k, m);
        let mut check = Tally::new();
        let (mut n_orbits, mut sum, mut sep) = (0u64, 0u64, 0u64);
        for_each_matching_orbit(q, &g, |o, size| {
            n_orbits += 1;
            sum += size;
            let c = counts_direct(k, m, o);
            if c.connected() {
                check.add(crossing_signature(k as u8, m as u8, &c), size, crossing_orientable(k, o), || Example {
                    domain: String::new(),
                    range: String::new(),
                    pairing: Vec::new(),
                });
            } else {
                sep += size;
            }
        });
        let strip = |t: &Tally| -> Vec<(RawSignature, u64, u64)> {
            let mut v: Vec<_> =
                t.classes.iter().map(|(s, c)| (s.clone(), c.orientable, c.non_orientable)).collect();
            v.sort();
            v
        };
        if sum != total || sep != separated || strip(&check) != strip(&mine) {
            return Err(crate::Error::Internal(format!("crossing {k},{m}: orbit enumeration disagrees")));
        }
        orbits = Some((g.len() as u64, n_orbits, sum));
    }
    tally.merge(mine);
    Ok(CrossingCertificate { k: k as u8, m: m as u8, pairings: total, separated, orbits })
}
